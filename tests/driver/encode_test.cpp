#include "driver/encode.h"

#include <gtest/gtest.h>

#include "driver/error.h"

namespace phosphor {
namespace {

DisplaySpec small_display(int w, int h, int levels, int bpp, BitOrder order, int pitch = 0) {
  DisplaySpec d;
  d.name = "test";
  d.width = w;
  d.height = h;
  d.levels = LevelTable::linear(levels);
  d.layout = FramebufferLayout{bpp, order, MemoryOrder::kRowMajor, pitch};
  validate(d);
  return d;
}

TEST(Encode, OneBitMsbFirstPacksLeftmostPixelIntoBit7) {
  const DisplaySpec d = small_display(10, 1, 2, 1, BitOrder::kMsbFirst);
  LevelFrame f(10, 1, 1);
  f.at(0, 0) = 1;
  f.at(7, 0) = 1;
  f.at(8, 0) = 1;
  const auto bytes = encode(d, f);
  ASSERT_EQ(bytes.size(), 2u);
  EXPECT_EQ(bytes[0], 0b10000001);
  EXPECT_EQ(bytes[1], 0b10000000);  // padding bits are zero
}

TEST(Encode, OneBitLsbFirstPacksLeftmostPixelIntoBit0) {
  const DisplaySpec d = small_display(8, 1, 2, 1, BitOrder::kLsbFirst);
  LevelFrame f(8, 1, 1);
  f.at(0, 0) = 1;
  f.at(6, 0) = 1;
  EXPECT_EQ(encode(d, f)[0], 0b01000001);
}

TEST(Encode, TwoBitsPerPixelFourLevels) {
  const DisplaySpec d = small_display(4, 1, 4, 2, BitOrder::kMsbFirst);
  LevelFrame f(4, 1, 1);
  f.at(0, 0) = 3;
  f.at(1, 0) = 2;
  f.at(2, 0) = 1;
  f.at(3, 0) = 0;
  EXPECT_EQ(encode(d, f)[0], 0b11100100);
}

TEST(Encode, PitchPadsEachRow) {
  const DisplaySpec d = small_display(9, 2, 2, 1, BitOrder::kMsbFirst, 4);
  LevelFrame f(9, 2, 1, 1);
  const auto bytes = encode(d, f);
  ASSERT_EQ(bytes.size(), 8u);
  EXPECT_EQ(bytes[0], 0xff);
  EXPECT_EQ(bytes[1], 0x80);
  EXPECT_EQ(bytes[2], 0);
  EXPECT_EQ(bytes[3], 0);
  EXPECT_EQ(bytes[4], 0xff);
}

TEST(Encode, RoundTripsEveryLevelAtEveryDepth) {
  for (int bpp : {1, 2, 4, 8}) {
    for (BitOrder order : {BitOrder::kMsbFirst, BitOrder::kLsbFirst}) {
      const int levels = 1 << bpp;
      const DisplaySpec d = small_display(37, 5, levels, bpp, order, bpp == 8 ? 40 : 0);
      LevelFrame f(37, 5, 1);
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 37; ++x) f.at(x, y) = static_cast<uint8_t>((x * 7 + y * 3) % levels);
      EXPECT_EQ(decode(d, encode(d, f)), f) << "bpp=" << bpp;
    }
  }
}

TEST(Encode, RejectsWrongSizes) {
  const DisplaySpec d = small_display(8, 8, 2, 1, BitOrder::kMsbFirst);
  EXPECT_THROW(encode(d, LevelFrame(4, 8, 1)), Error);
  EXPECT_THROW(decode(d, std::vector<uint8_t>(7)), Error);
}

TEST(Encode, DecodeRejectsValuesThatAreNoLevel) {
  DisplaySpec d = small_display(1, 1, 3, 2, BitOrder::kMsbFirst);
  EXPECT_THROW(decode(d, {0b11000000}), Error);  // 3 is not a level of a 3-level display
}

TEST(DisplaySpec, ValidateNamesTheProblem) {
  DisplaySpec d = small_display(8, 8, 2, 1, BitOrder::kMsbFirst);
  d.layout.bits_per_pixel = 3;
  EXPECT_THROW(validate(d), Error);
  d.layout.bits_per_pixel = 1;
  d.levels = LevelTable::linear(4);
  try {
    validate(d);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bits_per_pixel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace phosphor
