#include "sim/hid/hid_display_device.h"

#include <algorithm>
#include <string>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/hid/blit.h"
#include "driver/hid/report_bits.h"

namespace phosphor::sim {
namespace {

using namespace hid::protocol;

// Writes short items with the smallest data size that keeps the value's meaning
// (signed items such as Logical Maximum need a size whose sign bit is clear).
class DescriptorWriter {
 public:
  void item(ItemType type, uint8_t tag, uint32_t value, bool is_signed = false) {
    int bytes = 1;
    if (is_signed ? (value > 0x7F) : (value > 0xFF)) bytes = 2;
    if (is_signed ? (value > 0x7FFF) : (value > 0xFFFF)) bytes = 4;
    const uint8_t size_code = bytes == 4 ? 3 : static_cast<uint8_t>(bytes);
    out_.push_back(static_cast<uint8_t>((tag << 4) | (static_cast<uint8_t>(type) << 2) | size_code));
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<uint8_t>(value >> (8 * i)));
  }
  void global(uint8_t tag, uint32_t v, bool is_signed = false) { item(ItemType::kGlobal, tag, v, is_signed); }
  void local(uint8_t tag, uint32_t v) { item(ItemType::kLocal, tag, v); }
  void main(uint8_t tag, uint32_t v) { item(ItemType::kMain, tag, v); }
  void end_collection() { out_.push_back(0xC0); }
  std::vector<uint8_t> take() { return std::move(out_); }

 private:
  std::vector<uint8_t> out_;
};

constexpr uint32_t kConstVarAbs = kFlagConstant | kFlagVariable;
constexpr uint32_t kDataVarAbs = kFlagVariable;

}  // namespace

std::vector<uint8_t> hid_display_report_descriptor(const HidDisplayConfig& config) {
  const DisplaySpec& s = config.spec;
  DescriptorWriter w;
  w.global(kGlobalUsagePage, kPageAuxiliaryDisplay);
  w.local(kLocalUsage, kUsageAuxiliaryDisplay);
  w.main(kMainCollection, kCollectionApplication);

  w.local(kLocalUsage, kUsageDisplayAttributesReport);
  w.main(kMainCollection, kCollectionLogical);
  w.global(kGlobalReportId, kHidFeatureAttributesId);
  w.local(kLocalUsage, kUsageBitmapSizeX);
  w.local(kLocalUsage, kUsageBitmapSizeY);
  w.global(kGlobalLogicalMinimum, 0);
  w.global(kGlobalLogicalMaximum, 0xFFFF, true);
  w.global(kGlobalReportSize, 16);
  w.global(kGlobalReportCount, 2);
  w.main(kMainFeature, kConstVarAbs);
  w.local(kLocalUsage, kUsageBitDepthFormat);
  w.global(kGlobalLogicalMaximum, 0xFF, true);
  w.global(kGlobalReportSize, 8);
  w.global(kGlobalReportCount, 1);
  w.main(kMainFeature, kConstVarAbs);
  w.local(kLocalUsage, kUsageMaxBlitSize);
  w.global(kGlobalLogicalMaximum, 0xFFFF, true);
  w.global(kGlobalReportSize, 16);
  w.main(kMainFeature, kConstVarAbs);
  w.end_collection();

  if (config.brightness) {
    w.local(kLocalUsage, kUsageDisplayControlReport);
    w.main(kMainCollection, kCollectionLogical);
    w.global(kGlobalReportId, kHidFeatureBrightnessId);
    w.local(kLocalUsage, kUsageDisplayBrightness);
    w.global(kGlobalLogicalMaximum, 100, true);
    w.global(kGlobalReportSize, 8);
    w.global(kGlobalReportCount, 1);
    w.main(kMainFeature, kDataVarAbs);
    w.end_collection();
  }

  w.local(kLocalUsage, kUsageBlitReport);
  w.main(kMainCollection, kCollectionLogical);
  w.global(kGlobalReportId, kHidOutputBlitId);
  w.local(kLocalUsage, kUsageBlitRectangleX1);
  w.local(kLocalUsage, kUsageBlitRectangleY1);
  w.local(kLocalUsage, kUsageBlitRectangleX2);
  w.local(kLocalUsage, kUsageBlitRectangleY2);
  w.global(kGlobalLogicalMaximum, static_cast<uint32_t>(std::max(s.width, s.height) - 1), true);
  w.global(kGlobalReportSize, 16);
  w.global(kGlobalReportCount, 4);
  w.main(kMainOutput, kDataVarAbs);
  w.local(kLocalUsage, kUsageBlitData);
  w.global(kGlobalLogicalMaximum, 0xFF, true);
  w.global(kGlobalReportSize, 8);
  w.global(kGlobalReportCount, config.blit_capacity);
  w.main(kMainOutput, kDataVarAbs | kFlagBufferedBytes);
  w.end_collection();

  w.local(kLocalUsage, 0x2D);  // Display Status
  w.main(kMainCollection, kCollectionLogical);
  w.global(kGlobalReportId, kHidInputStatusId);
  w.local(kLocalUsage, 0x2E);  // Stat Not Ready
  w.local(kLocalUsage, 0x2F);  // Stat Ready
  w.global(kGlobalLogicalMinimum, 1);
  w.global(kGlobalLogicalMaximum, 2, true);
  w.global(kGlobalReportSize, 8);
  w.global(kGlobalReportCount, 1);
  w.main(kMainInput, 0);  // Data, Array, Abs
  w.end_collection();

  w.end_collection();
  return w.take();
}

HidDisplayDevice::HidDisplayDevice(HidDisplayConfig config)
    : config_(std::move(config)),
      bits_per_pixel_(config_.spec.layout.bits_per_pixel),
      values_(config_.spec.width, config_.spec.height, 1),
      brightness_(config_.initial_brightness) {
  validate(config_.spec);
  if (config_.spec.width > 0xFFFF || config_.spec.height > 0xFFFF) {
    throw Error(ErrorCode::kInvalidInput, "simulated HID display '" + config_.spec.name +
                                              "' is larger than the 16-bit Blit Rectangle fields allow");
  }
  if (config_.blit_capacity == 0 || config_.blit_capacity > 0xFFFF) {
    throw Error(ErrorCode::kInvalidInput, "simulated HID display blit capacity " +
                                              std::to_string(config_.blit_capacity) + " is outside 1..65535");
  }
  descriptor_ = config_.descriptor_override ? *config_.descriptor_override : hid_display_report_descriptor(config_);
  blit_payload_bytes_ = 8 + config_.blit_capacity;
}

std::optional<std::vector<uint8_t>> HidDisplayDevice::get_report(ReportType type, uint8_t id) const {
  if (type == ReportType::kFeature) {
    if (auto it = config_.feature_override.find(id); it != config_.feature_override.end()) return it->second;
    if (id == kHidFeatureAttributesId) {
      std::vector<uint8_t> p(7, 0);
      hid::write_bits(p.data(), p.size(), 0, 16, static_cast<uint32_t>(config_.spec.width));
      hid::write_bits(p.data(), p.size(), 16, 16, static_cast<uint32_t>(config_.spec.height));
      hid::write_bits(p.data(), p.size(), 32, 8, static_cast<uint32_t>(bits_per_pixel_));
      hid::write_bits(p.data(), p.size(), 40, 16, config_.blit_capacity);
      return p;
    }
    if (id == kHidFeatureBrightnessId && config_.brightness) {
      return std::vector<uint8_t>{static_cast<uint8_t>(brightness_)};
    }
  }
  if (type == ReportType::kInput && id == kHidInputStatusId) return std::vector<uint8_t>{2};  // Stat Ready
  return std::nullopt;
}

bool HidDisplayDevice::set_report(ReportType type, uint8_t id, const uint8_t* payload, size_t size) {
  if (type == ReportType::kFeature && id == kHidFeatureBrightnessId && config_.brightness) {
    if (size != 1) return refuse("brightness report of " + std::to_string(size) + " bytes, expected 1");
    if (payload[0] > 100) return refuse("brightness " + std::to_string(payload[0]) + " outside 0..100");
    brightness_ = payload[0];
    return true;
  }
  if (type == ReportType::kOutput && id == kHidOutputBlitId) return blit(payload, size);
  return refuse("SET_REPORT type " + std::to_string(static_cast<int>(type)) + " ID " + std::to_string(id) +
                " is not a report this device accepts");
}

bool HidDisplayDevice::output_report(const uint8_t* data, size_t size) {
  if (size == 0) return refuse("empty output report");
  if (data[0] != kHidOutputBlitId) return refuse("output report ID " + std::to_string(data[0]) + " is unknown");
  return blit(data + 1, size - 1);
}

bool HidDisplayDevice::refuse(const std::string& why) {
  ++refused_;
  last_refusal_ = why;
  return false;
}

bool HidDisplayDevice::blit(const uint8_t* payload, size_t size) {
  if (size != blit_payload_bytes_) {
    return refuse("blit report of " + std::to_string(size) + " payload bytes, expected " +
                  std::to_string(blit_payload_bytes_));
  }
  const uint32_t x1 = hid::read_bits(payload, size, 0, 16), y1 = hid::read_bits(payload, size, 16, 16);
  const uint32_t x2 = hid::read_bits(payload, size, 32, 16), y2 = hid::read_bits(payload, size, 48, 16);
  const auto w = static_cast<uint32_t>(config_.spec.width), h = static_cast<uint32_t>(config_.spec.height);
  if (x1 > x2 || y1 > y2 || x2 >= w || y2 >= h) {
    return refuse("blit rectangle (" + std::to_string(x1) + "," + std::to_string(y1) + ")-(" + std::to_string(x2) +
                  "," + std::to_string(y2) + ") is outside the " + std::to_string(w) + "x" + std::to_string(h) +
                  " bitmap");
  }
  const Rect r{static_cast<int>(x1), static_cast<int>(y1), static_cast<int>(x2 - x1 + 1), static_cast<int>(y2 - y1 + 1)};
  if (hid::blit_data_bytes(r, bits_per_pixel_) > config_.blit_capacity) {
    return refuse("blit of " + std::to_string(r.width) + "x" + std::to_string(r.height) + " pixels needs " +
                  std::to_string(hid::blit_data_bytes(r, bits_per_pixel_)) + " bytes; the report carries " +
                  std::to_string(config_.blit_capacity));
  }
  // Unpack into a scratch rectangle first so a refused blit changes nothing.
  LevelFrame scratch(r.width, r.height, 1);
  hid::unpack_blit(payload + 8, Rect{0, 0, r.width, r.height}, bits_per_pixel_, scratch);
  const int levels = config_.spec.level_count();
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      if (scratch.at(x, y) >= levels) {
        return refuse("pixel (" + std::to_string(r.x + x) + "," + std::to_string(r.y + y) + ") value " +
                      std::to_string(scratch.at(x, y)) + " is not one of the " + std::to_string(levels) + " levels");
      }
    }
  }
  for (int y = 0; y < r.height; ++y) {
    std::copy(scratch.row(y), scratch.row(y) + r.width, values_.row(r.y + y) + r.x);
  }
  ++blits_;
  blit_pixels_ += static_cast<uint64_t>(r.width) * r.height;
  return true;
}

DisplayModel HidDisplayDevice::model() const {
  DisplayModel m(config_.spec);
  m.load_framebuffer(encode(config_.spec, values_));
  return m;
}

}  // namespace phosphor::sim
