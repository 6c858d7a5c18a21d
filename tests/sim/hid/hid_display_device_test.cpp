#include "sim/hid/hid_display_device.h"

#include <gtest/gtest.h>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/hid/auxdisplay_layout.h"
#include "driver/hid/blit.h"
#include "driver/hid/report_bits.h"

namespace phosphor::sim {
namespace {

using hid::protocol::ReportType;

DisplaySpec spec(int w, int h, int levels, int bpp) {
  DisplaySpec d;
  d.name = "hid-test";
  d.width = w;
  d.height = h;
  d.levels = LevelTable::linear(levels);
  d.layout = FramebufferLayout{bpp, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
  return d;
}

HidDisplayConfig config(int w = 128, int h = 64, int levels = 2, int bpp = 1) {
  HidDisplayConfig c;
  c.spec = spec(w, h, levels, bpp);
  return c;
}

TEST(HidDisplayDevice, DescriptorDescribesItself) {
  const HidDisplayDevice dev(config(800, 480));
  const auto& bytes = dev.report_descriptor();
  const hid::AuxDisplayLayout l = hid::find_aux_display_layout(hid::parse(bytes.data(), bytes.size()));
  EXPECT_EQ(l.size_x.report_id, kHidFeatureAttributesId);
  EXPECT_EQ(l.size_x.bits, 16u);
  ASSERT_TRUE(l.max_blit_size.has_value());
  ASSERT_TRUE(l.brightness.has_value());
  EXPECT_EQ(l.brightness->logical_maximum, 100);
  EXPECT_EQ(l.blit_report_id, kHidOutputBlitId);
  EXPECT_EQ(l.x1.logical_maximum, 799);
  EXPECT_EQ(l.blit_data_offset, 8u);
  EXPECT_EQ(l.blit_data_capacity, 256u);

  const auto attributes = dev.get_report(ReportType::kFeature, kHidFeatureAttributesId);
  ASSERT_TRUE(attributes.has_value());
  ASSERT_EQ(attributes->size(), l.size_x.report_bytes);
  EXPECT_EQ(hid::read_bits(attributes->data(), attributes->size(), l.size_x.bit_offset, 16), 800u);
  EXPECT_EQ(hid::read_bits(attributes->data(), attributes->size(), l.size_y.bit_offset, 16), 480u);
  EXPECT_EQ(hid::read_bits(attributes->data(), attributes->size(), l.bit_depth.bit_offset, 8), 1u);
  EXPECT_EQ(hid::read_bits(attributes->data(), attributes->size(), l.max_blit_size->bit_offset, 16), 256u);
}

TEST(HidDisplayDevice, WithoutBrightnessNoBrightnessUsage) {
  HidDisplayConfig c = config();
  c.brightness = false;
  const HidDisplayDevice dev(c);
  const auto& b = dev.report_descriptor();
  EXPECT_FALSE(hid::find_aux_display_layout(hid::parse(b.data(), b.size())).brightness.has_value());
  EXPECT_FALSE(dev.get_report(ReportType::kFeature, kHidFeatureBrightnessId).has_value());
}

TEST(HidDisplayDevice, BlitsLandInTheFramebuffer) {
  HidDisplayDevice dev(config(40, 10, 4, 2));
  const auto& b = dev.report_descriptor();
  const hid::AuxDisplayLayout l = hid::find_aux_display_layout(hid::parse(b.data(), b.size()));
  LevelFrame f(40, 10, 1);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 40; ++x) f.at(x, y) = static_cast<uint8_t>((x + y) % 4);
  for (const Rect& r : hid::plan_blits(Rect{0, 0, 40, 10}, 2, l.blit_data_capacity)) {
    const auto report = hid::build_blit_report(l, f, r, 2);
    ASSERT_TRUE(dev.output_report(report.data(), report.size())) << dev.last_refusal();
  }
  EXPECT_EQ(dev.stored_values(), f);
  EXPECT_EQ(decode(dev.spec(), dev.model().framebuffer()), f);
  EXPECT_EQ(dev.blit_pixels(), 400u);
}

TEST(HidDisplayDevice, SetReportOutputIsABlitToo) {
  HidDisplayDevice dev(config(16, 4));
  const auto& b = dev.report_descriptor();
  const hid::AuxDisplayLayout l = hid::find_aux_display_layout(hid::parse(b.data(), b.size()));
  LevelFrame f(16, 4, 1);
  f.at(15, 3) = 1;
  const auto report = hid::build_blit_report(l, f, Rect{0, 0, 16, 4}, 1);
  ASSERT_TRUE(dev.set_report(ReportType::kOutput, report[0], report.data() + 1, report.size() - 1));
  EXPECT_EQ(dev.stored_values().at(15, 3), 1);
}

TEST(HidDisplayDevice, RefusesBadBlitsAndChangesNothing) {
  HidDisplayDevice dev(config(16, 4, 3, 2));  // three levels in 2-bit pixels: value 3 is invalid
  const auto& b = dev.report_descriptor();
  const hid::AuxDisplayLayout l = hid::find_aux_display_layout(hid::parse(b.data(), b.size()));
  LevelFrame f(16, 4, 1);
  f.at(1, 1) = 3;
  auto report = hid::build_blit_report(l, f, Rect{0, 0, 16, 4}, 2);
  EXPECT_FALSE(dev.output_report(report.data(), report.size()));
  EXPECT_NE(dev.last_refusal().find("not one of the 3 levels"), std::string::npos) << dev.last_refusal();

  f.at(1, 1) = 2;
  report = hid::build_blit_report(l, f, Rect{0, 0, 16, 4}, 2);
  hid::write_bits(report.data() + 1, report.size() - 1, l.x2.bit_offset, 16, 16);  // X2 past the edge
  EXPECT_FALSE(dev.output_report(report.data(), report.size()));
  EXPECT_NE(dev.last_refusal().find("outside the 16x4 bitmap"), std::string::npos) << dev.last_refusal();

  report.pop_back();  // short report
  EXPECT_FALSE(dev.output_report(report.data(), report.size()));
  EXPECT_EQ(dev.refused(), 3u);
  EXPECT_EQ(dev.stored_values(), LevelFrame(16, 4, 1));
}

TEST(HidDisplayDevice, BrightnessIsAFeature) {
  HidDisplayDevice dev(config());
  const uint8_t fifty = 50, too_bright = 101;
  EXPECT_TRUE(dev.set_report(ReportType::kFeature, kHidFeatureBrightnessId, &fifty, 1));
  EXPECT_EQ(dev.brightness(), 50);
  EXPECT_EQ((*dev.get_report(ReportType::kFeature, kHidFeatureBrightnessId))[0], 50);
  EXPECT_FALSE(dev.set_report(ReportType::kFeature, kHidFeatureBrightnessId, &too_bright, 1));
  EXPECT_EQ(dev.brightness(), 50);
}

TEST(HidDisplayDevice, HostileOverridesAreServed) {
  HidDisplayConfig c = config();
  c.descriptor_override = std::vector<uint8_t>{0xA1, 0x01};
  c.feature_override[kHidFeatureAttributesId] = {0x00};
  const HidDisplayDevice dev(c);
  EXPECT_EQ(dev.report_descriptor(), (std::vector<uint8_t>{0xA1, 0x01}));
  EXPECT_EQ(dev.get_report(ReportType::kFeature, kHidFeatureAttributesId)->size(), 1u);
}

TEST(HidDisplayDevice, RefusesAnImpossibleConfiguration) {
  HidDisplayConfig c = config();
  c.blit_capacity = 0;
  EXPECT_THROW(HidDisplayDevice{c}, Error);
}

}  // namespace
}  // namespace phosphor::sim
