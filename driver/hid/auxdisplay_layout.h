// Where a bitmapped Auxiliary Display keeps its usages: found by walking a parsed report
// descriptor (driver/hid/report_descriptor.h) for the page-0x14 usages phosphor drives.
// The layout is checked against the descriptor here, so the transport and the packers
// can index reports without further bounds questions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "driver/hid/report_descriptor.h"

namespace phosphor::hid {

// One element of one field: report, bit position, width and logical range.
struct FieldRef {
  ReportType type = ReportType::kFeature;
  uint8_t report_id = 0;
  uint32_t report_bytes = 0;  // payload bytes of the whole report (no ID byte)
  uint32_t bit_offset = 0;
  uint32_t bits = 0;          // 1..32
  int64_t logical_minimum = 0;
  int64_t logical_maximum = 0;
};

struct AuxDisplayLayout {
  bool uses_report_ids = false;
  // Feature constants the host reads.
  FieldRef size_x, size_y, bit_depth;
  std::optional<FieldRef> max_blit_size;
  // The Blit Report (output).
  uint8_t blit_report_id = 0;
  uint32_t blit_report_bytes = 0;  // payload bytes, without the ID byte
  FieldRef x1, y1, x2, y2;
  uint32_t blit_data_offset = 0;    // byte offset of Blit Data inside the payload
  uint32_t blit_data_capacity = 0;  // bytes of Blit Data one report carries
  // Display Brightness as a Feature, when the device offers it.
  std::optional<FieldRef> brightness;
};

// The layout of the first Auxiliary Display application collection. Throws
// Error(kUnsupported) naming the missing or unusable usage when the descriptor does not
// describe a bitmapped display phosphor can drive.
AuxDisplayLayout find_aux_display_layout(const ReportDescriptor& descriptor);

// Whether the descriptor has an Auxiliary Display application collection at all.
bool has_aux_display_collection(const ReportDescriptor& descriptor);

}  // namespace phosphor::hid
