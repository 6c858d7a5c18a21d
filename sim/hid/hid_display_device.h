// The simulated HID bitmapped display: a HID Auxiliary Display (usage page 0x14) written
// once as a transport-independent state machine over the display model. It answers the
// HID class requests a host makes (GET_DESCRIPTOR(Report), GET_REPORT, SET_REPORT,
// output reports on the interrupt OUT endpoint); bridges put it behind a USB device
// (sim/usb, umockdev) or call it in process.
//
// Reports it declares (report IDs are used, so byte 0 of every report is the ID):
//   Feature 1 (constants): Bitmap Size X (16 bits), Bitmap Size Y (16), Bit Depth Format
//     (8, = bits per pixel), Max Blit Size (16, = Blit Data bytes per report)
//   Feature 2: Display Brightness 0..100 (8 bits), when configured
//   Output 3, Blit Report collection: X1, Y1, X2, Y2 (16 bits each, inclusive corners),
//     Blit Data (Buffered Bytes, `blit_capacity` bytes)
//   Input 4: Display Status (Stat Not Ready / Stat Ready)
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/level_frame.h"
#include "driver/protocol/hid_auxdisplay.h"
#include "sim/display_model.h"

namespace phosphor::sim {

inline constexpr uint8_t kHidFeatureAttributesId = 1;
inline constexpr uint8_t kHidFeatureBrightnessId = 2;
inline constexpr uint8_t kHidOutputBlitId = 3;
inline constexpr uint8_t kHidInputStatusId = 4;

struct HidDisplayConfig {
  DisplaySpec spec;              // size and levels; bits per pixel from spec.layout
  uint32_t blit_capacity = 256;  // Blit Data bytes per Blit Report (HUT example: 256)
  bool brightness = true;        // offer Display Brightness
  int initial_brightness = 100;

  // A hostile or broken device, for fault tests: bytes served instead of the generated
  // report descriptor, and feature report payloads (no ID byte) served instead of the
  // real ones, keyed by report ID.
  std::optional<std::vector<uint8_t>> descriptor_override;
  std::map<uint8_t, std::vector<uint8_t>> feature_override;
};

class HidDisplayDevice {
 public:
  explicit HidDisplayDevice(HidDisplayConfig config);

  const HidDisplayConfig& config() const { return config_; }
  const DisplaySpec& spec() const { return config_.spec; }

  // The report descriptor the device serves (generated, or the override).
  const std::vector<uint8_t>& report_descriptor() const { return descriptor_; }

  // GET_REPORT: the report payload without the ID byte, or nullopt when the device
  // refuses the request (a protocol stall on the wire).
  std::optional<std::vector<uint8_t>> get_report(hid::protocol::ReportType type, uint8_t id) const;
  // SET_REPORT: false when the device refuses it (a protocol stall).
  bool set_report(hid::protocol::ReportType type, uint8_t id, const uint8_t* payload, size_t size);
  // An output report arriving on the interrupt OUT endpoint, byte 0 = report ID.
  // False when the device refuses it (the endpoint halts).
  bool output_report(const uint8_t* data, size_t size);

  // What the display holds: stored values per pixel (level numbers for kLevelNumber),
  // and the same as framebuffer bytes in the display model.
  const LevelFrame& stored_values() const { return values_; }
  DisplayModel model() const;
  int brightness() const { return brightness_; }

  // Counters and the last refusal, for tests and reports.
  uint64_t blits() const { return blits_; }
  uint64_t blit_pixels() const { return blit_pixels_; }
  uint64_t refused() const { return refused_; }
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  bool refuse(const std::string& why);
  bool blit(const uint8_t* payload, size_t size);

  HidDisplayConfig config_;
  int bits_per_pixel_;
  std::vector<uint8_t> descriptor_;
  uint32_t blit_payload_bytes_;
  LevelFrame values_;
  int brightness_;
  uint64_t blits_ = 0;
  uint64_t blit_pixels_ = 0;
  uint64_t refused_ = 0;
  std::string last_refusal_;
};

// The report descriptor a device with this configuration declares.
std::vector<uint8_t> hid_display_report_descriptor(const HidDisplayConfig& config);

}  // namespace phosphor::sim
