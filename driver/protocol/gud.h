// GUD (Generic USB Display) protocol, version 1: the wire structures and constants, shared
// by the libusb host (driver/usb) and the simulated display (sim/gud).
//
// GUD has no formal specification: "it's the Linux implementation that defines the
// protocol" (notro/gud wiki). These definitions follow the kernel's MIT-licensed header
// include/drm/gud.h and the host driver drivers/gpu/drm/gud/ (gud_drv.c, gud_pipe.c,
// gud_connector.c); RGB888 is from kernel commit 83d7b6d54b8e. Written independently here.
//
// Transport: one vendor-class (0xff) interface with one bulk OUT endpoint (found from the
// descriptors, never hard-coded). Every request is a vendor request to the interface:
// bmRequestType 0xc1 (IN) or 0x41 (OUT), wIndex = interface number, wValue = connector
// index for connector requests, else 0. All multi-byte fields are little-endian and the
// structures are packed; parse and build them only through the helpers below, which do the
// byte order explicitly so the code is correct on any host.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace phosphor::gud {

// ---- identification ---------------------------------------------------------------------

inline constexpr uint32_t kDisplayMagic = 0x1d50614d;  // first 4 bytes of the display descriptor
inline constexpr uint8_t kProtocolVersion = 1;
inline constexpr uint8_t kInterfaceClass = 0xff;  // vendor specific
inline constexpr uint8_t kRequestTypeIn = 0xc1;   // device-to-host | vendor | interface
inline constexpr uint8_t kRequestTypeOut = 0x41;  // host-to-device | vendor | interface

// VID:PID pairs of the kernel's gud_id_table; a device with another pair is still a GUD
// display when it has the vendor interface and the magic (the host's --to usb:VID:PID).
struct UsbId {
  uint16_t vendor;
  uint16_t product;
  bool operator==(const UsbId&) const = default;
};
inline constexpr UsbId kDefaultIds[] = {{0x1d50, 0x614d}, {0x16d0, 0x10a9}};

// Timeouts of the Linux host (USB_CTRL_GET_TIMEOUT and gud_usb_bulk()).
inline constexpr int kControlTimeoutMs = 5000;
inline constexpr int kBulkTimeoutMs = 3000;

// ---- requests (bRequest) ----------------------------------------------------------------

enum Request : uint8_t {
  kReqGetStatus = 0x00,                 // IN  u8 status of the previous request
  kReqGetDescriptor = 0x01,             // IN  DisplayDescriptor
  kReqGetFormats = 0x40,                // IN  u8[] pixel formats, at most kMaxFormats
  kReqGetProperties = 0x41,             // IN  Property[] (plane), at most kMaxProperties
  kReqGetConnectors = 0x50,             // IN  ConnectorDescriptor[], at most kMaxConnectors
  kReqGetConnectorProperties = 0x51,    // IN  Property[], wValue = connector
  kReqGetConnectorTvModeValues = 0x52,  // IN  char[kTvModeNameLength][], wValue = connector
  kReqSetConnectorForceDetect = 0x53,   // OUT -, wValue = connector
  kReqGetConnectorStatus = 0x54,        // IN  u8 ConnectorStatus, wValue = connector
  kReqGetConnectorModes = 0x55,         // IN  DisplayMode[], wValue = connector
  kReqGetConnectorEdid = 0x56,          // IN  EDID, multiple of 128, at most kMaxEdidLength
  kReqSetBuffer = 0x60,                 // OUT SetBuffer, right before the bulk transfer
  kReqSetStateCheck = 0x61,             // OUT State (+ properties); STALL + INVALID_PARAMETER rejects
  kReqSetStateCommit = 0x62,            // OUT -, applies the last checked state
  kReqSetControllerEnable = 0x63,       // OUT u8 0/1
  kReqSetDisplayEnable = 0x64,          // OUT u8 0/1
};

std::string_view request_name(uint8_t request);

// ---- status (GET_STATUS reply) -------------------------------------------------------------

enum Status : uint8_t {
  kStatusOk = 0x00,
  kStatusBusy = 0x01,
  kStatusRequestNotSupported = 0x02,
  kStatusProtocolError = 0x03,
  kStatusInvalidParameter = 0x04,
  kStatusError = 0x05,
};

std::string_view status_name(uint8_t status);  // "GUD_STATUS_BUSY", or "GUD_STATUS_0x2a"

// ---- reply length caps (what the Linux host requests) --------------------------------------

inline constexpr size_t kMaxFormats = 32;
inline constexpr size_t kMaxProperties = 32;
inline constexpr size_t kMaxConnectors = 32;
inline constexpr size_t kMaxModes = 128;
inline constexpr size_t kMaxEdidLength = 2048;
inline constexpr size_t kTvModeNameLength = 16;
inline constexpr size_t kMaxTvModes = 16;
// The host never allocates more than this for the device's transfer buffer ("Prevent a
// misbehaving device from allocating loads of RAM", gud_drv.c).
inline constexpr uint32_t kMaxBufferSizeCap = 64u * 1024 * 1024;

// ---- display descriptor (GET_DESCRIPTOR, 30 bytes) -----------------------------------------

inline constexpr uint32_t kDisplayFlagStatusOnSet = 1u << 0;  // host GET_STATUSes after each SET
inline constexpr uint32_t kDisplayFlagFullUpdate = 1u << 1;   // whole frame every time; no LZ4
inline constexpr uint8_t kCompressionLz4 = 1u << 0;

struct DisplayDescriptor {
  static constexpr size_t kSize = 30;
  uint32_t magic = kDisplayMagic;
  uint8_t version = kProtocolVersion;
  uint32_t flags = 0;
  uint8_t compression = 0;
  uint32_t max_buffer_size = 0;  // 0: the host computes it from the largest mode
  uint32_t min_width = 0, max_width = 0;
  uint32_t min_height = 0, max_height = 0;

  std::vector<uint8_t> serialize() const;
  // nullopt when `bytes` is not exactly kSize long.
  static std::optional<DisplayDescriptor> parse(std::span<const uint8_t> bytes);
};

// ---- pixel formats (GET_FORMATS, State.format) ---------------------------------------------

enum PixelFormat : uint8_t {
  kFormatR1 = 0x01,        // 1 bpp grey, 8 px/byte, MSB = leftmost, 1 = on; rows byte aligned
  kFormatR8 = 0x08,        // 8 bpp grey
  kFormatXrgb1111 = 0x20,  // 4 bpp, 2 px/byte, high nibble first
  kFormatRgb332 = 0x30,
  kFormatRgb565 = 0x40,    // 16 bpp little-endian
  kFormatRgb888 = 0x50,
  kFormatXrgb8888 = 0x80,
  kFormatArgb8888 = 0x81,
};

std::string_view format_name(uint8_t format);  // "R1", …; "" for codes GUD does not define
// Bits per pixel of a defined format, 0 for unknown codes.
int format_bits_per_pixel(uint8_t format);
// Bytes of one row `width` pixels wide (rows start on byte boundaries): R1 → ceil(w/8).
size_t format_pitch(uint8_t format, uint32_t width);
// Pixels that share one byte (8 for R1, 2 for XRGB1111, else 1): a damage rectangle's x is
// aligned down to a multiple of this (gud_flush_rect).
int format_block_width(uint8_t format);

// ---- properties (GET_PROPERTIES / GET_CONNECTOR_PROPERTIES / State, 10 bytes each) ---------

enum PropertyId : uint16_t {
  kPropTvLeftMargin = 1,
  kPropTvRightMargin = 2,
  kPropTvTopMargin = 3,
  kPropTvBottomMargin = 4,
  kPropTvMode = 5,
  kPropTvBrightness = 6,
  kPropTvContrast = 7,
  kPropTvFlickerReduction = 8,
  kPropTvOverscan = 9,
  kPropTvSaturation = 10,
  kPropTvHue = 11,
  kPropBacklightBrightness = 12,  // 0..100, perceptual, not linear PWM
  kPropRotation = 50,             // bitmask of kRotation*; kRotation0 is mandatory
};

inline constexpr uint64_t kRotation0 = 1u << 0;
inline constexpr uint64_t kRotation90 = 1u << 1;
inline constexpr uint64_t kRotation180 = 1u << 2;
inline constexpr uint64_t kRotation270 = 1u << 3;
inline constexpr uint64_t kReflectX = 1u << 4;
inline constexpr uint64_t kReflectY = 1u << 5;

struct Property {
  static constexpr size_t kSize = 10;
  uint16_t prop = 0;
  uint64_t val = 0;
  bool operator==(const Property&) const = default;
};

// ---- connectors (GET_CONNECTORS, 5 bytes each) ----------------------------------------------

enum ConnectorType : uint8_t {
  kConnectorPanel = 0, kConnectorVga = 1, kConnectorComposite = 2, kConnectorSvideo = 3,
  kConnectorComponent = 4, kConnectorDvi = 5, kConnectorDisplayPort = 6, kConnectorHdmi = 7,
};
inline constexpr uint32_t kConnectorFlagPollStatus = 1u << 0;  // host polls status every 10 s
inline constexpr uint32_t kConnectorFlagInterlace = 1u << 1;
inline constexpr uint32_t kConnectorFlagDoublescan = 1u << 2;

struct ConnectorDescriptor {
  static constexpr size_t kSize = 5;
  uint8_t connector_type = kConnectorPanel;  // unknown types are treated as a panel
  uint32_t flags = 0;
};

// GET_CONNECTOR_STATUS reply.
inline constexpr uint8_t kConnectorStatusMask = 0x03;
inline constexpr uint8_t kConnectorStatusDisconnected = 0;
inline constexpr uint8_t kConnectorStatusConnected = 1;
inline constexpr uint8_t kConnectorStatusUnknown = 2;
inline constexpr uint8_t kConnectorStatusChanged = 1u << 7;

// ---- display modes (GET_CONNECTOR_MODES, 24 bytes each; State.mode) -------------------------

inline constexpr uint32_t kModeFlagPreferred = 1u << 10;

struct DisplayMode {
  static constexpr size_t kSize = 24;
  uint32_t clock = 0;  // kHz
  uint16_t hdisplay = 0, hsync_start = 0, hsync_end = 0, htotal = 0;
  uint16_t vdisplay = 0, vsync_start = 0, vsync_end = 0, vtotal = 0;
  uint32_t flags = 0;  // DRM mode flags, plus kModeFlagPreferred
  bool operator==(const DisplayMode&) const = default;

  // A mode whose timings are just the size (what gud-pico reports).
  static DisplayMode native(uint16_t width, uint16_t height);
};

// ---- SET_BUFFER (25 bytes) ------------------------------------------------------------------

struct SetBuffer {
  static constexpr size_t kSize = 25;
  uint32_t x = 0, y = 0, width = 0, height = 0;
  uint32_t length = 0;             // uncompressed bytes: pitch(width) · height
  uint8_t compression = 0;         // 0 or kCompressionLz4
  uint32_t compressed_length = 0;  // bytes of the bulk transfer when compressed
  bool operator==(const SetBuffer&) const = default;
};

// ---- SET_STATE_CHECK (26 + 10·n bytes) -------------------------------------------------------

struct State {
  static constexpr size_t kHeaderSize = DisplayMode::kSize + 2;
  DisplayMode mode;
  uint8_t format = 0;
  uint8_t connector = 0;
  std::vector<Property> properties;  // connector properties, then plane properties
};

// ---- byte-exact encoding of the structures above ---------------------------------------------

std::vector<uint8_t> serialize(const Property& p);
std::vector<uint8_t> serialize(const ConnectorDescriptor& c);
std::vector<uint8_t> serialize(const DisplayMode& m);
std::vector<uint8_t> serialize(const SetBuffer& s);
std::vector<uint8_t> serialize(const State& s);

// Arrays: nullopt when the length is not a whole number of elements or exceeds `max_count`.
std::optional<std::vector<Property>> parse_properties(std::span<const uint8_t> bytes,
                                                      size_t max_count = kMaxProperties);
std::optional<std::vector<ConnectorDescriptor>> parse_connectors(std::span<const uint8_t> bytes,
                                                                 size_t max_count = kMaxConnectors);
std::optional<std::vector<DisplayMode>> parse_modes(std::span<const uint8_t> bytes,
                                                    size_t max_count = kMaxModes);
std::optional<DisplayMode> parse_mode(std::span<const uint8_t> bytes);  // exactly 24 bytes
std::optional<SetBuffer> parse_set_buffer(std::span<const uint8_t> bytes);  // exactly 25 bytes
// Header plus a whole number of properties, at most kMaxProperties.
std::optional<State> parse_state(std::span<const uint8_t> bytes);

}  // namespace phosphor::gud
