// GudDisplay: a simulated GUD v1 display, written once as a transport-independent state
// machine over the display model: vendor control requests in, replies (or a stall and a
// status byte) out, bulk pixel data in. It validates every request the way device
// firmware does (notro/gud-pico: gud.c, driver.c) and lands each completed SET_BUFFER
// rectangle in its LevelFrame and DisplayModel.
//
// GudUsbDevice (below) gives it USB descriptors so any sim/bridge can attach it; the
// host side that drives it is driver/usb.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/level_frame.h"
#include "driver/protocol/gud.h"
#include "sim/display_model.h"
#include "sim/usb/usb_device.h"

namespace phosphor::sim::gud_sim {

struct GudDisplayConfig {
  DisplaySpec spec;
  // Formats offered; empty: R1 for a bilevel display, R8 for other grey ones, and for a
  // colour display the narrowest of XRGB1111, RGB332, RGB565, XRGB8888 that holds its levels.
  std::vector<uint8_t> formats;
  uint32_t flags = 0;            // gud::kDisplayFlagStatusOnSet / kDisplayFlagFullUpdate
  bool lz4 = false;              // offer gud::kCompressionLz4
  uint32_t max_buffer_size = 0;  // 0: one whole frame in the widest offered format
  std::vector<gud::Property> connector_properties;  // e.g. {kPropBacklightBrightness, 100}
  std::vector<gud::Property> plane_properties;      // e.g. {kPropRotation, kRotation0}
  uint16_t vendor_id = 0x1d50;
  uint16_t product_id = 0x614d;
  std::string manufacturer = "phosphor";
  std::string product;  // default: "phosphor GUD <spec name>"
  std::string serial = "PHOSPHOR-0001";
  uint8_t bulk_endpoint = 0x03;  // gud-pico's; the host must find it from the descriptors
};

// What the display has seen, for tests and `serve-usbip`'s log.
struct GudDisplayStats {
  uint64_t control_requests = 0;
  uint64_t set_buffers = 0;
  uint64_t strips_completed = 0;   // SET_BUFFER rectangles fully received and shown
  uint64_t lz4_strips = 0;
  uint64_t bulk_bytes = 0;
  uint64_t rejected = 0;           // requests answered with a non-OK status
  uint64_t state_commits = 0;
};

class GudDisplay {
 public:
  explicit GudDisplay(GudDisplayConfig config);

  const GudDisplayConfig& config() const { return config_; }
  gud::DisplayDescriptor descriptor() const;

  // A vendor request addressed to the GUD interface.
  usb::ControlResult control(const usb::SetupPacket& setup, std::span<const uint8_t> out);
  // Pixel data on the bulk OUT endpoint (any chunking; a transfer may span strips only
  // when the host sends exactly what SET_BUFFER announced).
  usb::BulkResult bulk_out(std::span<const uint8_t> data);

  // The level numbers on screen, and the display model holding them in the display's own
  // storage mode and layout.
  const LevelFrame& levels() const { return levels_; }
  const DisplayModel& model();
  const GudDisplayStats& stats() const { return stats_; }
  uint8_t status() const { return status_; }
  bool controller_enabled() const { return controller_enabled_; }
  bool display_enabled() const { return display_enabled_; }
  std::optional<gud::State> committed_state() const { return committed_; }
  std::optional<gud::SetBuffer> last_set_buffer() const { return last_set_buffer_; }

  // Test hook: the next `count` requests `request` fail with `status` (e.g. BUSY).
  void fail_next(uint8_t request, uint8_t status, int count = 1);
  // Back to power-on state (bus reset / re-plug), keeping what is on screen.
  void reset();

 private:
  usb::ControlResult reply(const usb::SetupPacket& setup, std::vector<uint8_t> data);
  usb::ControlResult fail(const usb::SetupPacket& setup, uint8_t status);
  usb::ControlResult set_buffer(const usb::SetupPacket& setup, std::span<const uint8_t> out);
  usb::ControlResult state_check(const usb::SetupPacket& setup, std::span<const uint8_t> out);
  void arm_full_frame();
  void finish_strip();
  uint8_t committed_format() const;

  GudDisplayConfig config_;
  DisplayModel model_;
  bool model_dirty_ = false;
  LevelFrame levels_;             // one channel, or r, g, b on a colour display
  std::vector<int> channel_levels_;  // level count of each channel of levels_
  uint8_t status_ = gud::kStatusOk;
  bool controller_enabled_ = false;
  bool display_enabled_ = false;
  std::optional<gud::State> checked_;
  std::optional<gud::State> committed_;
  std::optional<gud::SetBuffer> armed_;  // the strip the bulk endpoint expects
  std::optional<gud::SetBuffer> last_set_buffer_;
  std::vector<uint8_t> bulk_;            // bytes of the armed strip so far
  std::vector<uint8_t> decompressed_;
  uint8_t fail_request_ = 0;
  uint8_t fail_status_ = 0;
  int fail_count_ = 0;
  GudDisplayStats stats_;
};

// The display as a USB device: one vendor-class interface with one bulk OUT endpoint.
class GudUsbDevice : public usb::UsbDevice {
 public:
  explicit GudUsbDevice(GudDisplayConfig config);
  const usb::Descriptors& descriptors() const override { return descriptors_; }
  usb::BulkResult transfer_out(uint8_t endpoint, std::span<const uint8_t> data) override;
  void on_reset() override { display_.reset(); }

  GudDisplay& display() { return display_; }

 protected:
  usb::ControlResult on_control(const usb::SetupPacket& setup, std::span<const uint8_t> out) override;

 private:
  GudDisplay display_;
  usb::Descriptors descriptors_;
};

}  // namespace phosphor::sim::gud_sim
