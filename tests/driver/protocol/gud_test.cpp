#include "driver/protocol/gud.h"

#include <gtest/gtest.h>

#include "driver/protocol/gud_pixels.h"

namespace phosphor::gud {
namespace {

TEST(GudDisplayDescriptor, SerializesToTheThirtyLittleEndianBytesOfTheWire) {
  DisplayDescriptor d;
  d.flags = kDisplayFlagStatusOnSet;
  d.compression = kCompressionLz4;
  d.max_buffer_size = 0x01020304;
  d.min_width = d.max_width = 128;
  d.min_height = d.max_height = 64;
  const std::vector<uint8_t> expect = {0x4d, 0x61, 0x50, 0x1d, 1, 1, 0, 0, 0, 1, 4, 3, 2, 1, 128, 0, 0, 0,
                                       128,  0,    0,    0,    64, 0, 0, 0, 64, 0, 0, 0};
  EXPECT_EQ(d.serialize(), expect);
  auto back = DisplayDescriptor::parse(expect);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->magic, kDisplayMagic);
  EXPECT_EQ(back->max_buffer_size, 0x01020304u);
  EXPECT_EQ(back->max_height, 64u);
}

TEST(GudDisplayDescriptor, RejectsAnyOtherLength) {
  std::vector<uint8_t> b(29);
  EXPECT_FALSE(DisplayDescriptor::parse(b));
  b.resize(31);
  EXPECT_FALSE(DisplayDescriptor::parse(b));
}

TEST(GudStructs, HaveTheKernelSizes) {
  EXPECT_EQ(serialize(Property{kPropBacklightBrightness, 100}).size(), 10u);
  EXPECT_EQ(serialize(ConnectorDescriptor{}).size(), 5u);
  EXPECT_EQ(serialize(DisplayMode::native(128, 64)).size(), 24u);
  EXPECT_EQ(serialize(SetBuffer{}).size(), 25u);
  State s;
  s.properties = {{kPropBacklightBrightness, 50}, {kPropRotation, kRotation0}};
  EXPECT_EQ(serialize(s).size(), 26u + 20u);
}

TEST(GudSetBuffer, RoundTripsFieldForField) {
  SetBuffer sb{8, 16, 120, 48, 15 * 48, kCompressionLz4, 99};
  const auto bytes = serialize(sb);
  EXPECT_EQ(bytes[0], 8);
  EXPECT_EQ(bytes[20], kCompressionLz4);
  EXPECT_EQ(bytes[21], 99);
  auto back = parse_set_buffer(bytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, sb);
  EXPECT_FALSE(parse_set_buffer(std::span<const uint8_t>(bytes.data(), 24)));
}

TEST(GudState, ParsesHeaderAndProperties) {
  State s;
  s.mode = DisplayMode::native(800, 480);
  s.format = kFormatR8;
  s.properties = {{kPropBacklightBrightness, 70}};
  auto back = parse_state(serialize(s));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->mode, s.mode);
  EXPECT_EQ(back->format, kFormatR8);
  ASSERT_EQ(back->properties.size(), 1u);
  EXPECT_EQ(back->properties[0].val, 70u);
  auto bytes = serialize(s);
  bytes.push_back(0);  // a partial property
  EXPECT_FALSE(parse_state(bytes));
}

TEST(GudArrays, RejectPartialElementsAndTooMany) {
  std::vector<uint8_t> props(25);
  EXPECT_FALSE(parse_properties(props));
  props.resize(20);
  EXPECT_TRUE(parse_properties(props));
  props.resize(33 * 10);
  EXPECT_FALSE(parse_properties(props));
  std::vector<uint8_t> modes(129 * 24);
  EXPECT_FALSE(parse_modes(modes));
  modes.resize(2 * 24);
  auto m = parse_modes(modes);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->size(), 2u);
  EXPECT_FALSE(parse_connectors(std::vector<uint8_t>(7)));
  EXPECT_TRUE(parse_properties({}));  // "may return 0 bytes"
}

TEST(GudFormats, PitchAndBlockWidth) {
  EXPECT_EQ(format_pitch(kFormatR1, 128), 16u);
  EXPECT_EQ(format_pitch(kFormatR1, 121), 16u);
  EXPECT_EQ(format_pitch(kFormatR8, 121), 121u);
  EXPECT_EQ(format_pitch(kFormatXrgb1111, 3), 2u);
  EXPECT_EQ(format_pitch(kFormatRgb565, 10), 20u);
  EXPECT_EQ(format_pitch(0x02, 10), 0u);  // undefined code
  EXPECT_EQ(format_block_width(kFormatR1), 8);
  EXPECT_EQ(format_block_width(kFormatR8), 1);
  EXPECT_EQ(format_name(0x33), "");
  EXPECT_EQ(status_name(kStatusBusy), "GUD_STATUS_BUSY");
}

TEST(GudPixels, R1IsMsbFirstOneMeansOnRowsByteAligned) {
  LevelFrame f(10, 2, 1, 0);
  f.at(0, 0) = 1;
  f.at(9, 0) = 1;
  f.at(1, 1) = 1;
  const auto bytes = pack_rect(f, 2, {0, 0, 10, 2}, kFormatR1);
  EXPECT_EQ(bytes, (std::vector<uint8_t>{0x80, 0x40, 0x40, 0x00}));
  LevelFrame back(10, 2, 1, 0);
  ASSERT_TRUE(unpack_rect(bytes, 2, {0, 0, 10, 2}, kFormatR1, back));
  EXPECT_EQ(back, f);
  EXPECT_FALSE(unpack_rect(std::span<const uint8_t>(bytes.data(), 3), 2, {0, 0, 10, 2}, kFormatR1, back));
}

TEST(GudPixels, R8CarriesEveryLevelOfEveryLevelCountExactly) {
  for (int levels : {3, 4, 16, 32, 100, 255, 256}) {
    for (int k = 0; k < levels; ++k) {
      ASSERT_EQ(level_from_r8(r8_from_level(k, levels), levels), k) << levels << " levels, k=" << k;
    }
    EXPECT_EQ(r8_from_level(levels - 1, levels), 255);
    EXPECT_EQ(r8_from_level(0, levels), 0);
  }
  EXPECT_EQ(r8_from_level(1, 4), 85);
  EXPECT_EQ(r8_from_level(2, 4), 170);
}

TEST(GudPixels, RectanglesPackRelativeToTheirOrigin) {
  LevelFrame f(16, 4, 1, 0);
  f.at(9, 2) = 3;
  const auto bytes = pack_rect(f, 4, {8, 2, 4, 1}, kFormatR8);
  EXPECT_EQ(bytes, (std::vector<uint8_t>{0, 255, 0, 0}));
}

}  // namespace
}  // namespace phosphor::gud
