#include "driver/protocol/gud.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "driver/error.h"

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
  const auto bytes = pack_rect(f, {2}, {0, 0, 10, 2}, kFormatR1);
  EXPECT_EQ(bytes, (std::vector<uint8_t>{0x80, 0x40, 0x40, 0x00}));
  LevelFrame back(10, 2, 1, 0);
  ASSERT_TRUE(unpack_rect(bytes, {2}, {0, 0, 10, 2}, kFormatR1, back));
  EXPECT_EQ(back, f);
  EXPECT_FALSE(unpack_rect(std::span<const uint8_t>(bytes.data(), 3), {2}, {0, 0, 10, 2}, kFormatR1, back));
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
  const auto bytes = pack_rect(f, {4}, {8, 2, 4, 1}, kFormatR8);
  EXPECT_EQ(bytes, (std::vector<uint8_t>{0, 255, 0, 0}));
}

LevelFrame rgb_pixels(std::initializer_list<std::array<uint8_t, 3>> px) {
  LevelFrame f(static_cast<int>(px.size()), 1, 3, 0);
  int x = 0;
  for (const auto& p : px) {
    for (int c = 0; c < 3; ++c) f.at(x, 0, c) = p[c];
    ++x;
  }
  return f;
}

TEST(GudPixels, ColourFormatsPackAsTheKernelDefinesThem) {
  // RGB565 LE with 32/64/32 levels: fields carry k as it is.
  EXPECT_EQ(pack_rect(rgb_pixels({{31, 0, 0}, {0, 63, 0}, {0, 0, 31}}), {32, 64, 32}, {0, 0, 3, 1}, kFormatRgb565),
            (std::vector<uint8_t>{0x00, 0xf8, 0xe0, 0x07, 0x1f, 0x00}));
  // XRGB8888 LE: bytes b, g, r, x.
  EXPECT_EQ(pack_rect(rgb_pixels({{0x12, 0x34, 0x56}}), {256, 256, 256}, {0, 0, 1, 1}, kFormatXrgb8888),
            (std::vector<uint8_t>{0x56, 0x34, 0x12, 0x00}));
  EXPECT_EQ(pack_rect(rgb_pixels({{0x12, 0x34, 0x56}}), {256, 256, 256}, {0, 0, 1, 1}, kFormatArgb8888),
            (std::vector<uint8_t>{0x56, 0x34, 0x12, 0xff}));
  EXPECT_EQ(pack_rect(rgb_pixels({{0x12, 0x34, 0x56}}), {256, 256, 256}, {0, 0, 1, 1}, kFormatRgb888),
            (std::vector<uint8_t>{0x56, 0x34, 0x12}));
  // RGB332: r 7..5, g 4..2, b 1..0.
  EXPECT_EQ(pack_rect(rgb_pixels({{7, 0, 3}, {0, 7, 0}}), {8, 8, 4}, {0, 0, 2, 1}, kFormatRgb332),
            (std::vector<uint8_t>{0xe3, 0x1c}));
  // XRGB1111: two pixels a byte, the left in the high nibble, nibble 0RGB; odd width pads.
  EXPECT_EQ(pack_rect(rgb_pixels({{1, 0, 0}, {0, 0, 1}, {1, 1, 1}}), {2, 2, 2}, {0, 0, 3, 1}, kFormatXrgb1111),
            (std::vector<uint8_t>{0x41, 0x70}));
  // Levels short of the field are scaled: 32 levels into XRGB8888's 8 bits, 31 → 255.
  EXPECT_EQ(pack_rect(rgb_pixels({{31, 63, 16}}), {32, 64, 32}, {0, 0, 1, 1}, kFormatXrgb8888),
            (std::vector<uint8_t>{0x84, 0xff, 0xff, 0x00}));  // 16·255/31 = 131.6 → 132
}

TEST(GudPixels, EveryColourFormatCarriesEveryLevelThatFitsExactly) {
  const uint8_t formats[] = {kFormatXrgb1111, kFormatRgb332, kFormatRgb565, kFormatRgb888, kFormatXrgb8888,
                             kFormatArgb8888};
  for (uint8_t format : formats) {
    const ColourFields fields = *colour_fields(format);
    // Full fields and fields with fewer levels than codes (3 levels in 2 bits, ...).
    for (int shrink : {0, 1}) {
      std::vector<int> levels;
      for (int c = 0; c < 3; ++c) levels.push_back(std::max(2, (1 << fields.bits[c]) - shrink * ((1 << fields.bits[c]) / 3)));
      const int w = 37;  // odd: a half-filled last byte for XRGB1111
      LevelFrame f(w, 9, 3, 0);
      for (int y = 0; y < 9; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 3; ++c) f.at(x, y, c) = static_cast<uint8_t>((x * 7 + y * 13 + c * 5) % levels[c]);
      const Rect rect{0, 0, w, 9};
      const auto bytes = pack_rect(f, levels, rect, format);
      ASSERT_EQ(bytes.size(), format_pitch(format, w) * 9) << format_name(format);
      LevelFrame back(w, 9, 3, 0);
      ASSERT_TRUE(unpack_rect(bytes, levels, rect, format, back)) << format_name(format);
      EXPECT_EQ(back, f) << format_name(format) << " shrink " << shrink;
    }
  }
}

TEST(GudPixels, ChannelsMustMatchTheFormat) {
  LevelFrame grey(4, 1, 1, 0), colour(4, 1, 3, 0);
  EXPECT_THROW(pack_rect(grey, {2}, {0, 0, 4, 1}, kFormatRgb565), Error);
  EXPECT_THROW(pack_rect(colour, {32, 64, 32}, {0, 0, 4, 1}, kFormatR8), Error);
  const std::vector<uint8_t> bytes(8, 0);
  EXPECT_FALSE(unpack_rect(bytes, {2}, {0, 0, 4, 1}, kFormatRgb565, grey));
  EXPECT_TRUE(unpack_rect(bytes, {32, 64, 32}, {0, 0, 4, 1}, kFormatRgb565, colour));
  EXPECT_FALSE(is_colour_format(kFormatR8));
  EXPECT_TRUE(is_colour_format(kFormatXrgb1111));
}

}  // namespace
}  // namespace phosphor::gud
