// GudHost: the GUD v1 host protocol over one UsbLink, as the Linux driver speaks it
// (drivers/gpu/drm/gud): probe (find the vendor interface with the magic, read and
// validate descriptor, formats, properties, connectors and modes, every length capped),
// enable (state check, controller enable, commit, display enable), and flush (one
// SET_BUFFER + bulk OUT per strip that fits the device buffer, LZ4 when offered).
//
// Transfer helpers are layered like gud_drv.c: link control transfer → transfer() (a
// stall, or any SET on a STATUS_ON_SET device, reads GET_STATUS and maps it, in
// gud_status.cpp) → get()/set()/set_u8().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "driver/level_frame.h"
#include "driver/protocol/gud.h"
#include "driver/usb/usb_link.h"

namespace phosphor::usb {

struct GudTimeouts {
  int control_ms = gud::kControlTimeoutMs;
  int bulk_ms = gud::kBulkTimeoutMs;
};

struct GudConnector {
  gud::ConnectorDescriptor descriptor;
  std::vector<gud::Property> properties;
  uint8_t status = gud::kConnectorStatusUnknown;
  std::vector<gud::DisplayMode> modes;  // only modes that passed validation
};

// What probe() learnt, already validated.
struct GudDeviceInfo {
  uint8_t interface = 0;
  uint8_t bulk_endpoint = 0;
  gud::DisplayDescriptor descriptor;
  std::vector<uint8_t> formats;  // defined GUD formats, device order; unknown codes dropped
  std::vector<uint8_t> unknown_formats;
  std::vector<gud::Property> plane_properties;
  std::vector<GudConnector> connectors;
  uint32_t buffer_size = 0;      // bytes a strip may have (max_buffer_size, capped)
  bool lz4 = false;
  bool full_update = false;
  bool status_on_set = false;

  bool offers(uint8_t format) const;
  // The preferred mode of connector 0, else its first.
  const gud::DisplayMode& mode() const;
};

struct FlushStats {
  uint64_t strips = 0;
  uint64_t set_buffers = 0;
  uint64_t wire_bytes = 0;   // bytes of pixels before compression
  uint64_t bulk_bytes = 0;   // bytes on the bulk endpoint
  uint64_t lz4_strips = 0;
};

class GudHost {
 public:
  GudHost(UsbLink& link, GudTimeouts timeouts) : link_(link), timeouts_(timeouts) {}

  // Claims the first vendor-class interface with a bulk OUT endpoint whose display
  // descriptor carries the GUD magic, and reads everything the device describes.
  Status probe(GudDeviceInfo& info);
  // SET_STATE_CHECK {mode, format, connector 0, properties}, SET_CONTROLLER_ENABLE(1),
  // SET_STATE_COMMIT, SET_DISPLAY_ENABLE(1).
  Status enable(const GudDeviceInfo& info, uint8_t format);
  Status disable();

  // Sends `rect` of `frame` in `format`; `levels` holds the level count of each channel of
  // the frame (one for grey, r, g, b for colour; gud_pixels.h). With FULL_UPDATE the whole
  // frame goes and SET_BUFFER is sent only when `resend_set_buffer` (after a failure).
  Status flush(const GudDeviceInfo& info, uint8_t format, const LevelFrame& frame, const std::vector<int>& levels,
               Rect rect, bool resend_set_buffer, FlushStats& stats);

 private:
  Status transfer_in(uint8_t request, uint16_t value, std::span<uint8_t> buffer, size_t& received);
  Status transfer_out(uint8_t request, uint16_t value, std::span<const uint8_t> data);
  Status after_failure(uint8_t request, const Status& failed);
  // GET whose reply must be 1..buffer.size() bytes; `received` says how many came.
  Status get(uint8_t request, uint16_t value, std::span<uint8_t> buffer, size_t& received);
  Status set(uint8_t request, uint16_t value, std::span<const uint8_t> data);
  Status set_u8(uint8_t request, uint8_t value);
  Status read_descriptor(uint8_t interface, gud::DisplayDescriptor& out);
  Status read_connector(uint8_t index, const GudDeviceInfo& info, GudConnector& out);

  UsbLink& link_;
  GudTimeouts timeouts_;
  uint8_t interface_ = 0;
  bool status_on_set_ = false;
  std::vector<uint8_t> compress_buffer_;
};

}  // namespace phosphor::usb
