#include "driver/hid/auxdisplay_layout.h"

#include <gtest/gtest.h>

#include "driver/error.h"
#include "tests/driver/hid/descriptors.h"

namespace phosphor::hid {
namespace {

AuxDisplayLayout layout_of(const std::vector<uint8_t>& d) { return find_aux_display_layout(parse(d.data(), d.size())); }

TEST(AuxDisplayLayout, FindsTheHutExampleUsages) {
  const AuxDisplayLayout l = layout_of(testing::hut_bitmapped_display());
  EXPECT_TRUE(l.uses_report_ids);
  EXPECT_EQ(l.size_x.report_id, 1);
  EXPECT_EQ(l.size_x.bit_offset, 0u);
  EXPECT_EQ(l.size_y.bit_offset, 8u);
  EXPECT_EQ(l.bit_depth.bit_offset, 16u);
  EXPECT_EQ(l.bit_depth.bits, 8u);
  EXPECT_EQ(l.size_x.report_bytes, 15u);
  EXPECT_FALSE(l.max_blit_size.has_value());
  EXPECT_FALSE(l.brightness.has_value());
  EXPECT_EQ(l.blit_report_id, 2);
  EXPECT_EQ(l.x1.bit_offset, 0u);
  EXPECT_EQ(l.y1.bit_offset, 8u);
  EXPECT_EQ(l.x2.bit_offset, 16u);
  EXPECT_EQ(l.y2.bit_offset, 24u);
  EXPECT_EQ(l.x2.logical_maximum, 127);
  EXPECT_EQ(l.blit_data_offset, 4u);
  EXPECT_EQ(l.blit_data_capacity, 256u);
  EXPECT_EQ(l.blit_report_bytes, 260u);
}

TEST(AuxDisplayLayout, KeyboardIsNotADisplay) {
  const auto d = testing::boot_keyboard();
  const ReportDescriptor rd = parse(d.data(), d.size());
  EXPECT_FALSE(has_aux_display_collection(rd));
  try {
    find_aux_display_layout(rd);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUnsupported);
    EXPECT_NE(std::string(e.what()).find("0x14:0x02"), std::string::npos) << e.what();
  }
}

TEST(AuxDisplayLayout, MissingBlitDataIsNamed) {
  auto d = testing::hut_bitmapped_display();
  // Turn the Blit Data usage (09 8F) into a vendor-undefined usage (09 89).
  for (size_t i = 0; i + 1 < d.size(); ++i) {
    if (d[i] == 0x09 && d[i + 1] == 0x8F) d[i + 1] = 0x89;
  }
  try {
    layout_of(d);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kUnsupported);
    EXPECT_NE(std::string(e.what()).find("Blit Data"), std::string::npos) << e.what();
  }
}

TEST(AuxDisplayLayout, MissingBitmapSizeIsNamed) {
  auto d = testing::hut_bitmapped_display();
  for (size_t i = 0; i + 1 < d.size(); ++i) {
    if (d[i] == 0x09 && d[i + 1] == 0x81) d[i + 1] = 0x89;
  }
  try {
    layout_of(d);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Bitmap Size Y"), std::string::npos) << e.what();
  }
}

TEST(AuxDisplayLayout, BlitDataThatIsNotBytesIsRefused) {
  auto d = testing::hut_bitmapped_display();
  // The Blit Data item: 09 8F 26 FF 00 96 00 01 92 02 01; insert Report Size 4 before it.
  for (size_t i = 0; i + 1 < d.size(); ++i) {
    if (d[i] == 0x09 && d[i + 1] == 0x8F) {
      d.insert(d.begin() + static_cast<long>(i), {0x75, 0x04});
      break;
    }
  }
  EXPECT_THROW(layout_of(d), Error);
}

}  // namespace
}  // namespace phosphor::hid
