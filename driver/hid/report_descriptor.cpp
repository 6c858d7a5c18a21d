#include "driver/hid/report_descriptor.h"

#include <algorithm>
#include <array>
#include <string>

#include "driver/error.h"

namespace phosphor::hid {
namespace {

using namespace protocol;

std::string hex(unsigned value, int digits = 2) {
  static const char* kDigits = "0123456789abcdef";
  std::string s = "0x";
  for (int i = digits - 1; i >= 0; --i) s += kDigits[(value >> (4 * i)) & 0xF];
  return s;
}

// The state the HID spec calls the global item table (pushed and popped as a unit).
struct Globals {
  uint32_t usage_page = 0;
  int64_t logical_minimum = 0;
  int64_t logical_maximum = 0;
  uint32_t logical_maximum_raw = 0;
  int logical_maximum_bytes = 0;
  uint32_t report_size = 0;
  uint32_t report_count = 0;
  uint8_t report_id = 0;
  bool report_id_set = false;
};

// Local items, reset after every main item.
struct Locals {
  struct PendingUsage {
    uint32_t value;
    bool extended;  // a 4-byte usage that carries its own page
  };
  std::vector<std::pair<PendingUsage, PendingUsage>> ranges;  // single usages: first == last
  bool have_minimum = false;
  PendingUsage minimum{0, false};
  bool have_maximum = false;
  PendingUsage maximum{0, false};
  void clear() { *this = Locals{}; }
};

class Parser {
 public:
  Parser(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  ReportDescriptor run() {
    if (size_ > kMaxReportDescriptorBytes) {
      throw Error(ErrorCode::kLimit, "HID report descriptor of " + std::to_string(size_) +
                                         " bytes exceeds the " +
                                         std::to_string(kMaxReportDescriptorBytes) +
                                         "-byte limit; the device's descriptor is oversized");
    }
    if (size_ > 0 && data_ == nullptr) fail(0, "no descriptor bytes were given");
    size_t pos = 0;
    while (pos < size_) {
      offset_ = pos;
      const uint8_t prefix = data_[pos];
      if (prefix == kLongItemPrefix) {
        // Long item: FE bDataSize bLongItemTag data... No long item tags are defined, so
        // they are skipped after a bounds check.
        if (size_ - pos < 3) fail(pos, "long item header is truncated");
        const size_t length = data_[pos + 1];
        if (size_ - pos - 3 < length) {
          fail(pos, "long item declares " + std::to_string(length) + " data bytes but only " +
                        std::to_string(size_ - pos - 3) + " remain");
        }
        pos += 3 + length;
        continue;
      }
      const int size_code = prefix & 0x3;
      const size_t data_bytes = size_code == 3 ? 4 : static_cast<size_t>(size_code);
      if (size_ - pos - 1 < data_bytes) {
        fail(pos, "item " + hex(prefix) + " declares " + std::to_string(data_bytes) +
                      " data bytes but only " + std::to_string(size_ - pos - 1) + " remain");
      }
      uint32_t value = 0;
      for (size_t i = 0; i < data_bytes; ++i) value |= static_cast<uint32_t>(data_[pos + 1 + i]) << (8 * i);
      item(prefix, value, static_cast<int>(data_bytes));
      pos += 1 + data_bytes;
    }
    offset_ = size_;
    if (!open_.empty()) {
      fail(size_, std::to_string(open_.size()) + " collection(s) are never closed (missing End Collection)");
    }
    if (global_stack_depth_ != 0) fail(size_, "Push without a matching Pop");
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& what, ErrorCode code = ErrorCode::kProtocol) {
    throw Error(code, "HID report descriptor, byte " + std::to_string(at) + ": " + what +
                          "; the device's report descriptor is malformed (fix the device firmware "
                          "or use another device)");
  }

  static int64_t sign_extend(uint32_t value, int bytes) {
    if (bytes == 0) return 0;
    if (bytes == 4) return static_cast<int32_t>(value);
    const int bits = 8 * bytes;
    const uint32_t sign = 1u << (bits - 1);
    return static_cast<int64_t>(value ^ sign) - static_cast<int64_t>(sign);
  }

  void item(uint8_t prefix, uint32_t value, int bytes) {
    const uint8_t tag = prefix >> 4;
    const auto type = static_cast<ItemType>((prefix >> 2) & 0x3);
    switch (type) {
      case ItemType::kMain: return main_item(prefix, tag, value);
      case ItemType::kGlobal: return global_item(prefix, tag, value, bytes);
      case ItemType::kLocal: return local_item(prefix, tag, value, bytes);
      case ItemType::kReserved: fail(offset_, "item " + hex(prefix) + " has the reserved item type 3");
    }
  }

  void global_item(uint8_t prefix, uint8_t tag, uint32_t value, int bytes) {
    switch (tag) {
      case kGlobalUsagePage:
        if (value > 0xFFFF) fail(offset_, "usage page " + hex(value, 8) + " is wider than 16 bits");
        globals_.usage_page = value;
        return;
      case kGlobalLogicalMinimum: globals_.logical_minimum = sign_extend(value, bytes); return;
      case kGlobalLogicalMaximum:
        globals_.logical_maximum = sign_extend(value, bytes);
        globals_.logical_maximum_raw = value;
        globals_.logical_maximum_bytes = bytes;
        return;
      case kGlobalPhysicalMinimum:
      case kGlobalPhysicalMaximum:
      case kGlobalUnitExponent:
      case kGlobalUnit: return;  // physical units do not affect report layout
      case kGlobalReportSize:
        if (value == 0 || value > kMaxReportSizeBits) {
          fail(offset_, "report size " + std::to_string(value) + " bits is outside 1.." +
                            std::to_string(kMaxReportSizeBits));
        }
        globals_.report_size = value;
        return;
      case kGlobalReportId:
        if (value == 0 || value > 0xFF) {
          fail(offset_, "report ID " + std::to_string(value) + " is outside 1..255 (0 is reserved)");
        }
        if (!result_.uses_report_ids && any_main_item_) {
          fail(offset_, "a report ID appears after reports without one");
        }
        globals_.report_id = static_cast<uint8_t>(value);
        globals_.report_id_set = true;
        result_.uses_report_ids = true;
        return;
      case kGlobalReportCount:
        if (value > kMaxReportCount) {
          fail(offset_, "report count " + std::to_string(value) + " exceeds " + std::to_string(kMaxReportCount),
               ErrorCode::kLimit);
        }
        globals_.report_count = value;
        return;
      case kGlobalPush:
        if (global_stack_depth_ >= kMaxGlobalStackDepth) {
          fail(offset_, "Push nests deeper than " + std::to_string(kMaxGlobalStackDepth), ErrorCode::kLimit);
        }
        global_stack_[global_stack_depth_++] = globals_;
        return;
      case kGlobalPop:
        if (global_stack_depth_ == 0) fail(offset_, "Pop without a matching Push");
        globals_ = global_stack_[--global_stack_depth_];
        return;
      default: fail(offset_, "global item " + hex(prefix) + " has the reserved tag " + std::to_string(tag));
    }
  }

  void local_item(uint8_t prefix, uint8_t tag, uint32_t value, int bytes) {
    const Locals::PendingUsage usage{value, bytes == 4};
    switch (tag) {
      case kLocalUsage:
        add_range(usage, usage);
        return;
      case kLocalUsageMinimum:
        if (locals_.have_minimum) fail(offset_, "two Usage Minimum items without a Usage Maximum");
        locals_.have_minimum = true;
        locals_.minimum = usage;
        close_range_if_complete();
        return;
      case kLocalUsageMaximum:
        if (locals_.have_maximum) fail(offset_, "two Usage Maximum items without a Usage Minimum");
        locals_.have_maximum = true;
        locals_.maximum = usage;
        close_range_if_complete();
        return;
      case kLocalDesignatorIndex:
      case kLocalDesignatorMinimum:
      case kLocalDesignatorMaximum:
      case kLocalStringIndex:
      case kLocalStringMinimum:
      case kLocalStringMaximum:
      case kLocalDelimiter: return;  // do not affect report layout or usages we need
      default: fail(offset_, "local item " + hex(prefix) + " has the reserved tag " + std::to_string(tag));
    }
  }

  void add_range(Locals::PendingUsage first, Locals::PendingUsage last) {
    if (locals_.ranges.size() >= kMaxUsageRangesPerItem) {
      fail(offset_, "more than " + std::to_string(kMaxUsageRangesPerItem) + " usages before one main item",
           ErrorCode::kLimit);
    }
    locals_.ranges.emplace_back(first, last);
  }

  void close_range_if_complete() {
    if (locals_.have_minimum && locals_.have_maximum) {
      add_range(locals_.minimum, locals_.maximum);
      locals_.have_minimum = locals_.have_maximum = false;
    }
  }

  uint32_t extend(Locals::PendingUsage usage) const {
    return usage.extended ? usage.value : (globals_.usage_page << 16) | (usage.value & 0xFFFF);
  }

  std::vector<UsageRange> resolved_usages() {
    if (locals_.have_minimum || locals_.have_maximum) {
      fail(offset_, "Usage Minimum and Usage Maximum must come in pairs");
    }
    std::vector<UsageRange> out;
    out.reserve(locals_.ranges.size());
    for (const auto& [first, last] : locals_.ranges) {
      const UsageRange r{extend(first), extend(last)};
      if ((r.first >> 16) != (r.last >> 16)) fail(offset_, "a usage range spans two usage pages");
      if (r.last < r.first) fail(offset_, "Usage Maximum " + hex(r.last, 8) + " is below Usage Minimum " + hex(r.first, 8));
      out.push_back(r);
    }
    return out;
  }

  void main_item(uint8_t prefix, uint8_t tag, uint32_t value) {
    switch (tag) {
      case kMainInput: report_item(ReportType::kInput, value); break;
      case kMainOutput: report_item(ReportType::kOutput, value); break;
      case kMainFeature: report_item(ReportType::kFeature, value); break;
      case kMainCollection: {
        if (static_cast<int>(open_.size()) >= kMaxCollectionDepth) {
          fail(offset_, "collections nest deeper than " + std::to_string(kMaxCollectionDepth), ErrorCode::kLimit);
        }
        if (result_.collections.size() >= kMaxCollections) {
          fail(offset_, "more than " + std::to_string(kMaxCollections) + " collections", ErrorCode::kLimit);
        }
        const auto usages = resolved_usages();
        Collection c;
        c.type = static_cast<uint8_t>(value & 0xFF);
        c.usage = usages.empty() ? 0 : usages.front().first;
        c.parent = open_.empty() ? -1 : open_.back();
        result_.collections.push_back(c);
        open_.push_back(static_cast<int>(result_.collections.size()) - 1);
        break;
      }
      case kMainEndCollection:
        if (open_.empty()) fail(offset_, "End Collection without an open collection");
        open_.pop_back();
        break;
      default: fail(offset_, "main item " + hex(prefix) + " has the reserved tag " + std::to_string(tag));
    }
    locals_.clear();
  }

  void report_item(ReportType type, uint32_t flags) {
    if (result_.fields.size() >= kMaxFields) {
      fail(offset_, "more than " + std::to_string(kMaxFields) + " Input/Output/Feature items", ErrorCode::kLimit);
    }
    if (result_.uses_report_ids && !globals_.report_id_set) {
      fail(offset_, "a report without a report ID in a descriptor that uses report IDs");
    }
    any_main_item_ = true;
    if (globals_.report_count > 0 && globals_.report_size == 0) {
      fail(offset_, "an Input/Output/Feature item before any Report Size");
    }
    Field f;
    f.type = type;
    f.report_id = globals_.report_id;
    f.report_size = globals_.report_size;
    f.report_count = globals_.report_count;
    f.logical_minimum = globals_.logical_minimum;
    f.logical_maximum = globals_.logical_maximum;
    // Many devices write Logical Maximum 255 as one byte (0xFF) with a non-negative
    // minimum; read it as unsigned then, as Linux and Windows do.
    if (f.logical_minimum >= 0 && f.logical_maximum < 0) f.logical_maximum = globals_.logical_maximum_raw;
    if (f.logical_minimum > f.logical_maximum) {
      fail(offset_, "Logical Minimum " + std::to_string(f.logical_minimum) + " exceeds Logical Maximum " +
                        std::to_string(f.logical_maximum));
    }
    f.flags = flags;
    f.usages = resolved_usages();
    f.collection = open_.empty() ? -1 : open_.back();

    Report* report = nullptr;
    for (auto& r : result_.reports) {
      if (r.type == type && r.id == f.report_id) report = &r;
    }
    if (!report) {
      result_.reports.push_back(Report{type, f.report_id, 0});
      report = &result_.reports.back();
    }
    const uint64_t bits = static_cast<uint64_t>(f.report_size) * f.report_count;
    if (report->bits + bits > static_cast<uint64_t>(kMaxReportBytes) * 8) {
      fail(offset_, "report " + std::to_string(f.report_id) + " grows past " + std::to_string(kMaxReportBytes) +
                        " bytes", ErrorCode::kLimit);
    }
    f.bit_offset = report->bits;
    report->bits += static_cast<uint32_t>(bits);
    result_.fields.push_back(std::move(f));
  }

  const uint8_t* data_;
  size_t size_;
  size_t offset_ = 0;
  Globals globals_;
  std::array<Globals, kMaxGlobalStackDepth> global_stack_{};
  int global_stack_depth_ = 0;
  Locals locals_;
  std::vector<int> open_;
  bool any_main_item_ = false;
  ReportDescriptor result_;
};

}  // namespace

uint32_t Field::usage_of_element(uint32_t index) const {
  if (usages.empty()) return 0;
  uint64_t remaining = index;
  for (const auto& r : usages) {
    if (remaining < r.count()) return r.first + static_cast<uint32_t>(remaining);
    remaining -= r.count();
  }
  return usages.back().last;
}

bool Field::has_usage(uint32_t extended_usage) const {
  return std::any_of(usages.begin(), usages.end(), [&](const UsageRange& r) {
    return extended_usage >= r.first && extended_usage <= r.last;
  });
}

const Report* ReportDescriptor::find_report(ReportType type, uint8_t id) const {
  for (const auto& r : reports) {
    if (r.type == type && r.id == id) return &r;
  }
  return nullptr;
}

bool ReportDescriptor::inside(int collection, uint8_t type, uint32_t extended_usage) const {
  // Parents always precede children, so the walk ends within collections.size() steps.
  for (int c = collection; c >= 0 && c < static_cast<int>(collections.size()); c = collections[c].parent) {
    if (collections[c].type == type && collections[c].usage == extended_usage) return true;
  }
  return false;
}

bool ReportDescriptor::inside(int collection, uint32_t extended_usage) const {
  for (int c = collection; c >= 0 && c < static_cast<int>(collections.size()); c = collections[c].parent) {
    if (collections[c].usage == extended_usage) return true;
  }
  return false;
}

ReportDescriptor parse(const uint8_t* data, size_t size) { return Parser(data, size).run(); }

}  // namespace phosphor::hid
