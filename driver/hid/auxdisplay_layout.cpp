#include "driver/hid/auxdisplay_layout.h"

#include <string>

#include "driver/error.h"

namespace phosphor::hid {
namespace {

using namespace protocol;

constexpr uint32_t aux(uint16_t id) { return usage(kPageAuxiliaryDisplay, id); }

std::string usage_name(uint16_t id) {
  switch (id) {
    case kUsageBitmapSizeX: return "Bitmap Size X (0x14:0x80)";
    case kUsageBitmapSizeY: return "Bitmap Size Y (0x14:0x81)";
    case kUsageMaxBlitSize: return "Max Blit Size (0x14:0x82)";
    case kUsageBitDepthFormat: return "Bit Depth Format (0x14:0x83)";
    case kUsageBlitRectangleX1: return "Blit Rectangle X1 (0x14:0x8B)";
    case kUsageBlitRectangleY1: return "Blit Rectangle Y1 (0x14:0x8C)";
    case kUsageBlitRectangleX2: return "Blit Rectangle X2 (0x14:0x8D)";
    case kUsageBlitRectangleY2: return "Blit Rectangle Y2 (0x14:0x8E)";
    case kUsageBlitData: return "Blit Data (0x14:0x8F)";
    case kUsageDisplayBrightness: return "Display Brightness (0x14:0x46)";
    default: return "usage 0x14:" + std::to_string(id);
  }
}

[[noreturn]] void unsupported(const std::string& what) {
  throw Error(ErrorCode::kUnsupported,
              "HID report descriptor: " + what +
                  "; phosphor drives HID Auxiliary Display (page 0x14) bitmapped displays only");
}

int application_collection(const ReportDescriptor& d) {
  for (size_t i = 0; i < d.collections.size(); ++i) {
    if (d.collections[i].type == kCollectionApplication &&
        d.collections[i].usage == aux(kUsageAuxiliaryDisplay)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool inside_app(const ReportDescriptor& d, int collection, int app) {
  for (int c = collection; c >= 0 && c < static_cast<int>(d.collections.size()); c = d.collections[c].parent) {
    if (c == app) return true;
  }
  return false;
}

// The element carrying `id` among the variable fields of `type` inside the application.
std::optional<FieldRef> find_element(const ReportDescriptor& d, int app, ReportType type, uint16_t id,
                                     uint32_t within_collection_usage = 0) {
  for (const auto& f : d.fields) {
    if (f.type != type || !f.is_variable() || !inside_app(d, f.collection, app)) continue;
    if (within_collection_usage && !d.inside(f.collection, within_collection_usage)) continue;
    for (uint32_t i = 0; i < f.report_count; ++i) {
      if (f.usage_of_element(i) != aux(id)) continue;
      if (f.report_size > 32) unsupported(usage_name(id) + " is " + std::to_string(f.report_size) + " bits wide (at most 32)");
      const Report* r = d.find_report(type, f.report_id);
      FieldRef ref;
      ref.type = type;
      ref.report_id = f.report_id;
      ref.report_bytes = r->payload_bytes();
      ref.bit_offset = f.bit_offset + i * f.report_size;
      ref.bits = f.report_size;
      ref.logical_minimum = f.logical_minimum;
      ref.logical_maximum = f.logical_maximum;
      return ref;
    }
  }
  return std::nullopt;
}

FieldRef require(std::optional<FieldRef> ref, uint16_t id, const char* where) {
  if (!ref) unsupported("no " + usage_name(id) + " " + where);
  return *ref;
}

}  // namespace

bool has_aux_display_collection(const ReportDescriptor& descriptor) {
  return application_collection(descriptor) >= 0;
}

AuxDisplayLayout find_aux_display_layout(const ReportDescriptor& d) {
  const int app = application_collection(d);
  if (app < 0) unsupported("no Auxiliary Display application collection (usage 0x14:0x02)");

  AuxDisplayLayout layout;
  layout.uses_report_ids = d.uses_report_ids;
  layout.size_x = require(find_element(d, app, ReportType::kFeature, kUsageBitmapSizeX), kUsageBitmapSizeX, "in a feature report");
  layout.size_y = require(find_element(d, app, ReportType::kFeature, kUsageBitmapSizeY), kUsageBitmapSizeY, "in a feature report");
  layout.bit_depth = require(find_element(d, app, ReportType::kFeature, kUsageBitDepthFormat), kUsageBitDepthFormat,
                             "in a feature report");
  layout.max_blit_size = find_element(d, app, ReportType::kFeature, kUsageMaxBlitSize);
  layout.brightness = find_element(d, app, ReportType::kFeature, kUsageDisplayBrightness);

  const uint32_t blit = aux(kUsageBlitReport);
  const char* in_blit = "in an output Blit Report collection (0x14:0x8A)";
  layout.x1 = require(find_element(d, app, ReportType::kOutput, kUsageBlitRectangleX1, blit), kUsageBlitRectangleX1, in_blit);
  layout.y1 = require(find_element(d, app, ReportType::kOutput, kUsageBlitRectangleY1, blit), kUsageBlitRectangleY1, in_blit);
  layout.x2 = require(find_element(d, app, ReportType::kOutput, kUsageBlitRectangleX2, blit), kUsageBlitRectangleX2, in_blit);
  layout.y2 = require(find_element(d, app, ReportType::kOutput, kUsageBlitRectangleY2, blit), kUsageBlitRectangleY2, in_blit);
  layout.blit_report_id = layout.x1.report_id;
  for (const FieldRef* c : {&layout.y1, &layout.x2, &layout.y2}) {
    if (c->report_id != layout.blit_report_id) unsupported("the Blit Rectangle corners are spread over several reports");
  }

  // Blit Data: an output field in the same report whose usage is Blit Data. It is
  // usually an array of Buffered Bytes; either way each element is one byte.
  const Field* data = nullptr;
  for (const auto& f : d.fields) {
    if (f.type == ReportType::kOutput && f.report_id == layout.blit_report_id && f.has_usage(aux(kUsageBlitData)) &&
        d.inside(f.collection, blit) && inside_app(d, f.collection, app)) {
      data = &f;
      break;
    }
  }
  if (!data) unsupported("no " + usage_name(kUsageBlitData) + " " + in_blit);
  if (data->report_size != 8) {
    unsupported(usage_name(kUsageBlitData) + " elements are " + std::to_string(data->report_size) +
                " bits; phosphor needs bytes (Report Size 8)");
  }
  if (data->bit_offset % 8 != 0) unsupported(usage_name(kUsageBlitData) + " does not start on a byte boundary");
  if (data->report_count == 0) unsupported(usage_name(kUsageBlitData) + " has Report Count 0");
  layout.blit_data_offset = data->bit_offset / 8;
  layout.blit_data_capacity = data->report_count;
  layout.blit_report_bytes = d.find_report(ReportType::kOutput, layout.blit_report_id)->payload_bytes();
  return layout;
}

}  // namespace phosphor::hid
