#include "driver/hid/report_descriptor.h"

#include <gtest/gtest.h>

#include <random>

#include "driver/error.h"
#include "tests/driver/hid/descriptors.h"

namespace phosphor::hid {
namespace {

using protocol::usage;

ReportDescriptor parse_vector(const std::vector<uint8_t>& d) { return parse(d.data(), d.size()); }

// Parses and returns the error; fails the test if parsing succeeds.
Error parse_error(const std::vector<uint8_t>& d) {
  try {
    parse_vector(d);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "descriptor parsed but should have been refused";
  return Error(ErrorCode::kOk, "");
}

TEST(ReportDescriptor, BootKeyboardHasEightByteInputAndOneByteOutput) {
  const auto d = parse_vector(testing::boot_keyboard());
  EXPECT_FALSE(d.uses_report_ids);
  ASSERT_EQ(d.reports.size(), 2u);
  const Report* in = d.find_report(ReportType::kInput, 0);
  const Report* out = d.find_report(ReportType::kOutput, 0);
  ASSERT_TRUE(in && out);
  EXPECT_EQ(in->payload_bytes(), 8u);
  EXPECT_EQ(out->payload_bytes(), 1u);
  ASSERT_EQ(d.collections.size(), 1u);
  EXPECT_EQ(d.collections[0].usage, usage(0x01, 0x06));  // Generic Desktop: Keyboard
  // The modifier byte: eight variable bits with usages E0..E7 (Keyboard page 0x07).
  const Field& mods = d.fields[0];
  EXPECT_TRUE(mods.is_variable());
  EXPECT_EQ(mods.usage_of_element(0), usage(0x07, 0xE0));
  EXPECT_EQ(mods.usage_of_element(7), usage(0x07, 0xE7));
  // The key array: six 8-bit elements at byte 2, an array of usages 0..0x65.
  const Field& keys = d.fields.back();
  EXPECT_FALSE(keys.is_variable());
  EXPECT_EQ(keys.bit_offset, 16u);
  EXPECT_EQ(keys.report_count, 6u);
  EXPECT_TRUE(keys.has_usage(usage(0x07, 0x04)));
  EXPECT_FALSE(keys.has_usage(usage(0x07, 0x66)));
}

TEST(ReportDescriptor, BootMouseReadsSignedLogicalMinimum) {
  const auto d = parse_vector(testing::boot_mouse());
  const Field& xy = d.fields.back();
  EXPECT_EQ(xy.logical_minimum, -127);
  EXPECT_EQ(xy.logical_maximum, 127);
  EXPECT_EQ(xy.usage_of_element(0), usage(0x01, 0x30));
  EXPECT_EQ(xy.usage_of_element(1), usage(0x01, 0x31));
  EXPECT_EQ(d.find_report(ReportType::kInput, 0)->payload_bytes(), 3u);
  ASSERT_EQ(d.collections.size(), 2u);
  EXPECT_EQ(d.collections[1].parent, 0);
}

TEST(ReportDescriptor, HutBitmappedDisplayExampleReportsAndSizes) {
  const auto d = parse_vector(testing::hut_bitmapped_display());
  EXPECT_TRUE(d.uses_report_ids);
  // Feature 1: three constants, then four soft buttons of 1 + 2 bytes.
  EXPECT_EQ(d.find_report(ReportType::kFeature, 1)->payload_bytes(), 15u);
  // Report ID is global: the status input and the palette output inherit ID 1.
  EXPECT_EQ(d.find_report(ReportType::kInput, 1)->payload_bytes(), 1u);
  EXPECT_EQ(d.find_report(ReportType::kOutput, 1)->payload_bytes(), 258u);
  EXPECT_EQ(d.find_report(ReportType::kOutput, 2)->payload_bytes(), 260u);
  EXPECT_EQ(d.find_report(ReportType::kInput, 2)->payload_bytes(), 1u);
  EXPECT_EQ(d.wire_bytes(*d.find_report(ReportType::kOutput, 2)), 261u);
}

TEST(ReportDescriptor, LogicalMaximumWrittenAsOneByte255IsUnsignedWhenMinimumIsNotNegative) {
  // Logical Min 0, Logical Max 0xFF (one byte), Report Size 8, Count 1, Input.
  const auto d = parse_vector({0x15, 0x00, 0x25, 0xFF, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02});
  EXPECT_EQ(d.fields[0].logical_maximum, 255);
}

TEST(ReportDescriptor, UsagePageAppliesToUsagesDeclaredBeforeIt) {
  // Usage 0x30 then Usage Page 0x01, as some devices order them (Linux applies the page).
  const auto d = parse_vector({0x09, 0x30, 0x05, 0x01, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02});
  EXPECT_EQ(d.fields[0].usage_of_element(0), usage(0x01, 0x30));
}

TEST(ReportDescriptor, FourByteUsageCarriesItsOwnPage) {
  const auto d = parse_vector({0x05, 0x01, 0x0B, 0x8F, 0x00, 0x14, 0x00, 0x75, 0x08, 0x95, 0x01, 0xB1, 0x02});
  EXPECT_EQ(d.fields[0].usage_of_element(0), usage(0x14, 0x8F));
}

TEST(ReportDescriptor, PushAndPopRestoreGlobals) {
  const auto d = parse_vector({0x75, 0x08, 0x95, 0x01, 0xA4, 0x75, 0x10, 0x81, 0x02, 0xB4, 0x81, 0x02});
  ASSERT_EQ(d.fields.size(), 2u);
  EXPECT_EQ(d.fields[0].report_size, 16u);
  EXPECT_EQ(d.fields[1].report_size, 8u);
  EXPECT_EQ(d.fields[1].bit_offset, 16u);
}

TEST(ReportDescriptor, LongItemsAreSkipped) {
  const auto d = parse_vector({0xFE, 0x03, 0x10, 0xAA, 0xBB, 0xCC, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02});
  EXPECT_EQ(d.fields.size(), 1u);
}

TEST(ReportDescriptor, EmptyDescriptorIsEmpty) {
  const auto d = parse(nullptr, 0);
  EXPECT_TRUE(d.fields.empty());
  EXPECT_TRUE(d.reports.empty());
}

// --- hostile descriptors ---------------------------------------------------------------

TEST(ReportDescriptorHostile, TruncatedItemDataNamesTheByte) {
  const Error e = parse_error({0x05, 0x01, 0x26, 0xFF});  // Logical Max wants 2 bytes
  EXPECT_EQ(e.code(), ErrorCode::kProtocol);
  EXPECT_NE(std::string(e.what()).find("byte 2"), std::string::npos) << e.what();
}

TEST(ReportDescriptorHostile, TruncatedFourByteItem) {
  EXPECT_EQ(parse_error({0x27, 0xFF, 0xFF}).code(), ErrorCode::kProtocol);
}

TEST(ReportDescriptorHostile, LongItemLongerThanTheDescriptor) {
  EXPECT_EQ(parse_error({0xFE, 0xFF, 0x10, 0x00}).code(), ErrorCode::kProtocol);
  EXPECT_EQ(parse_error({0xFE, 0x02}).code(), ErrorCode::kProtocol);
}

TEST(ReportDescriptorHostile, AbsurdReportCount) {
  const Error e = parse_error({0x75, 0x08, 0x97, 0xFF, 0xFF, 0xFF, 0xFF, 0x81, 0x02});
  EXPECT_EQ(e.code(), ErrorCode::kLimit);
  EXPECT_NE(std::string(e.what()).find("report count 4294967295"), std::string::npos) << e.what();
}

TEST(ReportDescriptorHostile, AbsurdReportSize) {
  EXPECT_EQ(parse_error({0x76, 0x00, 0x10, 0x95, 0x01, 0x81, 0x02}).code(), ErrorCode::kProtocol);  // 4096 bits
  EXPECT_EQ(parse_error({0x75, 0x00}).code(), ErrorCode::kProtocol);                                // 0 bits
}

TEST(ReportDescriptorHostile, ReportsThatGrowPastTheBufferLimit) {
  // 256-bit elements x 12288 = 384 KiB in one report.
  std::vector<uint8_t> d = {0x76, 0x00, 0x01, 0x96, 0x00, 0x30, 0x81, 0x02};
  EXPECT_EQ(parse_error(d).code(), ErrorCode::kLimit);
  // Many modest items that add up: 100 x (256 bits x 1000).
  std::vector<uint8_t> many = {0x76, 0x00, 0x01, 0x96, 0xE8, 0x03};
  for (int i = 0; i < 100; ++i) many.insert(many.end(), {0x81, 0x02});
  EXPECT_EQ(parse_error(many).code(), ErrorCode::kLimit);
}

TEST(ReportDescriptorHostile, DeepCollections) {
  std::vector<uint8_t> d;
  for (int i = 0; i < 40; ++i) d.insert(d.end(), {0xA1, 0x02});
  for (int i = 0; i < 40; ++i) d.push_back(0xC0);
  const Error e = parse_error(d);
  EXPECT_EQ(e.code(), ErrorCode::kLimit);
  EXPECT_NE(std::string(e.what()).find("deeper than 32"), std::string::npos) << e.what();
}

TEST(ReportDescriptorHostile, ManySiblingCollections) {
  std::vector<uint8_t> d;
  for (int i = 0; i < 300; ++i) d.insert(d.end(), {0xA1, 0x02, 0xC0});
  EXPECT_EQ(parse_error(d).code(), ErrorCode::kLimit);
}

TEST(ReportDescriptorHostile, UnbalancedCollections) {
  EXPECT_EQ(parse_error({0xC0}).code(), ErrorCode::kProtocol);
  EXPECT_EQ(parse_error({0xA1, 0x01, 0xA1, 0x02, 0xC0}).code(), ErrorCode::kProtocol);
}

TEST(ReportDescriptorHostile, PushPopMisuse) {
  EXPECT_EQ(parse_error({0xB4}).code(), ErrorCode::kProtocol);
  EXPECT_EQ(parse_error({0xA4}).code(), ErrorCode::kProtocol);
  std::vector<uint8_t> d(20, 0xA4);
  EXPECT_EQ(parse_error(d).code(), ErrorCode::kLimit);
}

TEST(ReportDescriptorHostile, ReportIdZeroAndMixedIds) {
  EXPECT_EQ(parse_error({0x85, 0x00}).code(), ErrorCode::kProtocol);
  // An ID-less report, then a report ID.
  EXPECT_EQ(parse_error({0x75, 0x08, 0x95, 0x01, 0x81, 0x02, 0x85, 0x01, 0x81, 0x02}).code(), ErrorCode::kProtocol);
}

TEST(ReportDescriptorHostile, ReservedItemTypeAndTags) {
  EXPECT_EQ(parse_error({0x0C}).code(), ErrorCode::kProtocol);  // type 3
  EXPECT_EQ(parse_error({0xF4, 0x00}).code(), ErrorCode::kProtocol);  // global tag 15
  EXPECT_EQ(parse_error({0x00}).code(), ErrorCode::kProtocol);  // main tag 0
}

TEST(ReportDescriptorHostile, UsageRanges) {
  // Maximum below minimum.
  EXPECT_EQ(parse_error({0x19, 0x10, 0x29, 0x01, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02}).code(), ErrorCode::kProtocol);
  // Minimum without maximum.
  EXPECT_EQ(parse_error({0x19, 0x10, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02}).code(), ErrorCode::kProtocol);
  // A vendor range of 65536 usages is stored as one range, not expanded.
  const auto d = parse_vector({0x06, 0x00, 0xFF, 0x19, 0x00, 0x2A, 0xFF, 0xFF, 0x75, 0x08, 0x95, 0x01, 0x81, 0x00});
  EXPECT_EQ(d.fields[0].usages.size(), 1u);
  EXPECT_EQ(d.fields[0].usages[0].count(), 65536u);
}

TEST(ReportDescriptorHostile, TooManyUsages) {
  std::vector<uint8_t> d;
  for (int i = 0; i < 300; ++i) d.insert(d.end(), {0x09, 0x01});
  EXPECT_EQ(parse_error(d).code(), ErrorCode::kLimit);
}

TEST(ReportDescriptorHostile, OversizedDescriptor) {
  std::vector<uint8_t> d(kMaxReportDescriptorBytes + 1, 0xA4);
  EXPECT_EQ(parse_error(d).code(), ErrorCode::kLimit);
}

TEST(ReportDescriptorHostile, LogicalMinimumAboveMaximum) {
  EXPECT_EQ(parse_error({0x15, 0x10, 0x25, 0x01, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}).code(), ErrorCode::kProtocol);
}

// Random and mutated bytes: the parser returns or throws phosphor::Error, nothing else
// (the sanitizer build turns any overflow into a failure). The fuzz target covers this
// properly; this keeps a fast deterministic sample in every run.
TEST(ReportDescriptorHostile, RandomAndMutatedInputOnlyEverThrowsError) {
  std::mt19937 rng(6);
  const std::vector<std::vector<uint8_t>> seeds = {testing::boot_keyboard(), testing::boot_mouse(),
                                                   testing::hut_bitmapped_display()};
  int parsed = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<uint8_t> d;
    if (i % 3 == 0) {
      d.resize(rng() % 64);
      for (auto& b : d) b = static_cast<uint8_t>(rng());
    } else {
      d = seeds[i % seeds.size()];
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        const size_t at = rng() % d.size();
        switch (rng() % 3) {
          case 0: d[at] = static_cast<uint8_t>(rng()); break;
          case 1: d.erase(d.begin() + static_cast<long>(at)); break;
          default: d.resize(at); break;
        }
        if (d.empty()) break;
      }
    }
    try {
      parse_vector(d);
      ++parsed;
    } catch (const Error&) {
      ++refused;
    }
  }
  EXPECT_EQ(parsed + refused, 3000);
  EXPECT_GT(parsed, 0);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace phosphor::hid
