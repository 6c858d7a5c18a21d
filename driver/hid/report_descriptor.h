// HID report descriptor parser (HID 1.11 §6.2.2): turns the bytes a device sends into
// the list of reports and fields it declares. Bounded and validating, because the bytes
// come from a device we do not trust: every count, size, depth and length is checked
// against the limits below before anything is stored, and a malformed descriptor is a
// phosphor::Error(kProtocol) naming the byte offset and the item, never a crash.
//
// Entry point for fuzzers: phosphor::hid::parse(data, size); it either returns or throws
// phosphor::Error, nothing else.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "driver/protocol/hid_auxdisplay.h"

namespace phosphor::hid {

using protocol::ReportType;

// Limits (Linux drivers/hid/hid-core.c uses the same report size/count bounds).
inline constexpr size_t kMaxReportDescriptorBytes = 4096;  // hidapi's HID_API_MAX_REPORT_DESCRIPTOR_SIZE
inline constexpr int kMaxCollectionDepth = 32;
inline constexpr size_t kMaxCollections = 256;
inline constexpr size_t kMaxFields = 1024;
inline constexpr int kMaxGlobalStackDepth = 16;
inline constexpr size_t kMaxUsageRangesPerItem = 256;
inline constexpr uint32_t kMaxReportSizeBits = 256;    // Linux: "invalid report_size"
inline constexpr uint32_t kMaxReportCount = 12288;     // Linux: HID_MAX_USAGES
inline constexpr uint32_t kMaxReportBytes = 16384;     // Linux: HID_MAX_BUFFER_SIZE, payload only

// A run of extended usages (page << 16 | id), first..last inclusive; a single Usage
// item is a run of one.
struct UsageRange {
  uint32_t first = 0;
  uint32_t last = 0;
  uint64_t count() const { return static_cast<uint64_t>(last) - first + 1; }
};

struct Collection {
  uint8_t type = 0;     // protocol::kCollectionApplication, ...
  uint32_t usage = 0;   // extended usage; 0 when the collection declared none
  int parent = -1;      // index into ReportDescriptor::collections, -1 at top level
};

// One Input, Output or Feature main item: report_count elements of report_size bits.
struct Field {
  ReportType type = ReportType::kInput;
  uint8_t report_id = 0;     // 0 when the descriptor uses no report IDs
  uint32_t bit_offset = 0;   // from the start of the report payload (after the ID byte)
  uint32_t report_size = 0;  // bits per element
  uint32_t report_count = 0;
  int64_t logical_minimum = 0;
  int64_t logical_maximum = 0;
  uint32_t flags = 0;  // protocol::kFlag*
  std::vector<UsageRange> usages;
  int collection = -1;  // innermost enclosing collection

  bool is_constant() const { return flags & protocol::kFlagConstant; }
  bool is_variable() const { return flags & protocol::kFlagVariable; }
  // The usage of element `index` of a variable field: the index-th usage declared,
  // the last one repeating when fewer were declared (HID 1.11 §6.2.2.8). 0 if none.
  uint32_t usage_of_element(uint32_t index) const;
  // Whether any element's usage (or any array usage) equals `extended_usage`.
  bool has_usage(uint32_t extended_usage) const;
};

struct Report {
  ReportType type = ReportType::kInput;
  uint8_t id = 0;
  uint32_t bits = 0;  // payload length in bits, without the report ID byte
  uint32_t payload_bytes() const { return (bits + 7) / 8; }
};

struct ReportDescriptor {
  std::vector<Collection> collections;
  std::vector<Field> fields;
  std::vector<Report> reports;
  bool uses_report_ids = false;

  const Report* find_report(ReportType type, uint8_t id) const;
  // Bytes on the wire in hidapi's convention: the ID byte (0 when IDs are unused,
  // which hidapi strips) plus the payload.
  size_t wire_bytes(const Report& report) const { return 1 + report.payload_bytes(); }
  // Whether collection `index` or one of its ancestors has this type and usage.
  bool inside(int collection, uint8_t type, uint32_t extended_usage) const;
  bool inside(int collection, uint32_t extended_usage) const;
};

// Parses a report descriptor. Throws phosphor::Error(kProtocol) for malformed input
// and Error(kLimit) for input past the limits above, with the byte offset.
ReportDescriptor parse(const uint8_t* data, size_t size);

}  // namespace phosphor::hid
