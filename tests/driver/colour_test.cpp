// Colour displays: one component per colour, each its own LevelTable and bit field.
#include <gtest/gtest.h>

#include <cmath>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/presets.h"

namespace phosphor {
namespace {

// r, g, b with {levels, bits, shift} each, in a row-major pixel of `bpp` bits.
DisplaySpec colour_display(int w, int h, int bpp, BitOrder order, const int (&f)[3][3], int pitch = 0) {
  DisplaySpec d;
  d.name = "colour-test";
  d.width = w;
  d.height = h;
  d.layout = FramebufferLayout{bpp, order, MemoryOrder::kRowMajor, pitch};
  d.theme = "colour";
  const char* names[3] = {"r", "g", "b"};
  for (int c = 0; c < 3; ++c) d.components.push_back({names[c], LevelTable::srgb(f[c][0]), f[c][1], f[c][2]});
  d.levels = finest_component_levels(d.components);
  validate(d);
  return d;
}

LevelFrame pixel(uint8_t r, uint8_t g, uint8_t b) {
  LevelFrame f(1, 1, 3);
  f.at(0, 0, 0) = r;
  f.at(0, 0, 1) = g;
  f.at(0, 0, 2) = b;
  return f;
}

// Every combination of levels the display can show appears in the frame (cycling).
LevelFrame every_combination(const DisplaySpec& d) {
  LevelFrame f(d.width, d.height, 3);
  size_t i = 0;
  for (int y = 0; y < d.height; ++y) {
    for (int x = 0; x < d.width; ++x, ++i) {
      size_t rest = i;
      for (int c = 0; c < 3; ++c) {
        const int l = d.components[c].levels.levels();
        f.at(x, y, c) = static_cast<uint8_t>(rest % l);
        rest /= l;
      }
    }
  }
  return f;
}

TEST(Colour, Rgb565PresetPacksLittleEndianWordsR15To11G10To5B4To0) {
  DisplaySpec d = find_display_preset("rgb565-320x240");
  ASSERT_TRUE(d.is_colour());
  EXPECT_EQ(d.channels(), 3);
  EXPECT_EQ(d.components[0].levels.levels(), 32);
  EXPECT_EQ(d.components[1].levels.levels(), 64);
  EXPECT_EQ(d.components[2].levels.levels(), 32);
  EXPECT_EQ(d.level_count(), 64) << "levels repeats the finest component";
  EXPECT_EQ(framebuffer_size(d), 320u * 240 * 2);
  d.width = d.height = 1;
  EXPECT_EQ(encode(d, pixel(31, 0, 0)), (std::vector<uint8_t>{0x00, 0xf8}));
  EXPECT_EQ(encode(d, pixel(0, 63, 0)), (std::vector<uint8_t>{0xe0, 0x07}));
  EXPECT_EQ(encode(d, pixel(0, 0, 31)), (std::vector<uint8_t>{0x1f, 0x00}));
  EXPECT_EQ(encode(d, pixel(0x10, 0x21, 0x03)), (std::vector<uint8_t>{0x23, 0x84}));  // 10000 100001 00011
}

TEST(Colour, Xrgb8888PresetStoresBytesBGRX) {
  DisplaySpec d = find_display_preset("xrgb8888-800x480");
  EXPECT_EQ(framebuffer_size(d), 800u * 480 * 4);
  d.width = d.height = 1;
  EXPECT_EQ(encode(d, pixel(0x12, 0x34, 0x56)), (std::vector<uint8_t>{0x56, 0x34, 0x12, 0x00}));
}

TEST(Colour, PresetLevelsAreSrgbCodedAndLinearInside) {
  const DisplaySpec& d = find_display_preset("rgb565-320x240");
  const LevelTable& g = d.components[1].levels;
  EXPECT_EQ(g.spacing(), LevelSpacing::kSrgb);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_EQ(g[63], 1.0);
  // sRGB code 32/63 = 0.50794 decodes to ((0.50794 + 0.055)/1.055)^2.4 = 0.22146.
  EXPECT_NEAR(g[32], std::pow((32.0 / 63 + 0.055) / 1.055, 2.4), 1e-12);
  EXPECT_NEAR(g[32], 0.22146, 1e-5);
}

TEST(Colour, EveryFormatRoundTripsEveryLevelCombination) {
  struct Case {
    const char* what;
    int bpp;
    BitOrder order;
    int f[3][3];
    int pitch;
  };
  const Case cases[] = {
      {"RGB565 LE", 16, BitOrder::kLsbFirst, {{32, 5, 11}, {64, 6, 5}, {32, 5, 0}}, 0},
      {"RGB565 BE, padded rows", 16, BitOrder::kMsbFirst, {{32, 5, 11}, {64, 6, 5}, {32, 5, 0}}, 40},
      {"XRGB8888", 32, BitOrder::kLsbFirst, {{256, 8, 16}, {256, 8, 8}, {256, 8, 0}}, 0},
      {"RGB332", 8, BitOrder::kMsbFirst, {{8, 3, 5}, {8, 3, 2}, {4, 2, 0}}, 0},
      {"XRGB1111, 2 px a byte, high nibble first", 4, BitOrder::kMsbFirst, {{2, 1, 2}, {2, 1, 1}, {2, 1, 0}}, 0},
      {"XRGB1111 low nibble first", 4, BitOrder::kLsbFirst, {{2, 1, 2}, {2, 1, 1}, {2, 1, 0}}, 0},
      {"levels short of the field (3, 5, 7 in 2, 3, 3 bits)", 8, BitOrder::kMsbFirst, {{3, 2, 6}, {5, 3, 3}, {7, 3, 0}}, 0},
      {"BGR order in the word", 16, BitOrder::kLsbFirst, {{32, 5, 0}, {64, 6, 5}, {32, 5, 11}}, 0},
  };
  for (const Case& c : cases) {
    // 19 x 13 = 247 pixels; tall enough for several rows, odd widths for the 4-bit case.
    const DisplaySpec d = colour_display(19, 13, c.bpp, c.order, c.f, c.pitch);
    const LevelFrame f = every_combination(d);
    const std::vector<uint8_t> fb = encode(d, f);
    EXPECT_EQ(fb.size(), framebuffer_size(d)) << c.what;
    EXPECT_EQ(decode(d, fb), f) << c.what;
  }
  // Every one of the 65536 RGB565 values is a pixel and comes back.
  const DisplaySpec d = colour_display(256, 256, 16, BitOrder::kLsbFirst, {{32, 5, 11}, {64, 6, 5}, {32, 5, 0}});
  const LevelFrame f = every_combination(d);
  EXPECT_EQ(decode(d, encode(d, f)), f);
}

TEST(Colour, XrgbFourBitPutsTheLeftPixelInTheHighNibble) {
  const DisplaySpec d = colour_display(2, 1, 4, BitOrder::kMsbFirst, {{2, 1, 2}, {2, 1, 1}, {2, 1, 0}});
  LevelFrame f(2, 1, 3);
  f.at(0, 0, 0) = 1;  // left: red 0b0100
  f.at(1, 0, 2) = 1;  // right: blue 0b0001
  EXPECT_EQ(encode(d, f), (std::vector<uint8_t>{0x41}));
}

TEST(Colour, BadFramesAndCodesAreNamedErrors) {
  const DisplaySpec d = colour_display(2, 1, 8, BitOrder::kMsbFirst, {{3, 2, 6}, {5, 3, 3}, {7, 3, 0}});
  try {
    encode(d, LevelFrame(2, 1, 1));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1 channel(s) but colour display 'colour-test' needs 3"), std::string::npos)
        << e.what();
  }
  LevelFrame f(2, 1, 3);
  f.at(1, 0, 1) = 5;
  try {
    encode(d, f);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pixel (1, 0) holds g level 5"), std::string::npos) << e.what();
  }
  // r code 3 in a 2-bit field with 3 levels names no level.
  try {
    decode(d, {0xc0, 0x00});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("stores r code 3, past its 3 levels"), std::string::npos) << e.what();
  }
  // A monochrome display refuses a colour frame.
  DisplaySpec mono = find_display_preset("bilevel-640x480");
  EXPECT_THROW(encode(mono, LevelFrame(mono.width, mono.height, 3)), Error);
}

TEST(Colour, ValidateNamesTheFieldAndTheFix) {
  auto error_of = [](DisplaySpec d) {
    try {
      validate(d);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const DisplaySpec good = find_display_preset("rgb565-320x240");
  DisplaySpec d = good;
  d.components[1].bits = 5;
  EXPECT_NE(error_of(d).find("components[1]: 64 levels do not fit in 5 bits; raise components[1].bits"),
            std::string::npos) << error_of(d);
  d = good;
  d.components[2].shift = 4;
  EXPECT_NE(error_of(d).find("components[2] overlaps the bits of an earlier component"), std::string::npos)
      << error_of(d);
  d = good;
  d.components[0].shift = 12;
  EXPECT_NE(error_of(d).find("lie outside the 16-bit pixel"), std::string::npos) << error_of(d);
  d = good;
  std::swap(d.components[0].name, d.components[2].name);
  EXPECT_NE(error_of(d).find("name the components r, g, b in this order"), std::string::npos) << error_of(d);
  d = good;
  d.layout.order = MemoryOrder::kTwoPlane;
  EXPECT_NE(error_of(d).find("needs a row-major layout"), std::string::npos) << error_of(d);
  d = good;
  d.storage = StorageMode::kGridVoltage;
  EXPECT_NE(error_of(d).find("set storage to \"level\""), std::string::npos) << error_of(d);
  d = good;
  d.theme = "green";
  EXPECT_NE(error_of(d).find("set theme to \"colour\""), std::string::npos) << error_of(d);
  d = good;
  d.components.pop_back();
  EXPECT_NE(error_of(d).find("has 2 colour components"), std::string::npos) << error_of(d);
  DisplaySpec mono = find_display_preset("bilevel-640x480");
  mono.theme = "colour";
  EXPECT_NE(error_of(mono).find("theme \"colour\" is for colour displays"), std::string::npos) << error_of(mono);
}

TEST(Colour, DamageCoversAPixelWhoseOnlyChangeIsBlue) {
  LevelFrame a(8, 4, 3), b(8, 4, 3);
  b.at(5, 2, 2) = 1;
  const auto r = damage(a, b);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, (Rect{5, 2, 1, 1}));
  b.at(1, 0, 0) = 3;
  EXPECT_EQ(*damage(a, b), (Rect{1, 0, 5, 3}));
}

TEST(Colour, ListedParametersNameEachComponent) {
  const auto lines = describe_parameters(find_display_preset("rgb565-320x240"));
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_NE(all.find("colour: r 32 srgb levels in bits 15..11; g 64 srgb levels in bits 10..5; b 32 srgb levels in bits 4..0"),
            std::string::npos) << all;
}

}  // namespace
}  // namespace phosphor
