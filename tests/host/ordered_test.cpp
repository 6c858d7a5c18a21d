#include "host/quantize/ordered.h"

#include <gtest/gtest.h>

#include "driver/error.h"
#include "host/quantize/quantizer.h"

namespace phosphor::quantize {
namespace {

LevelFrame dither_flat(float intensity, const LevelTable& levels, int size = 4) {
  return ordered_dither(Frame<float>(size, size, 1, intensity), levels, seed_matrix_2x2());
}

TEST(Ordered, SeedMatrixIsThreeOneZeroTwo) {
  const DitherMatrix d = seed_matrix_2x2();
  EXPECT_EQ(d(0, 0), 3);
  EXPECT_EQ(d(0, 1), 1);
  EXPECT_EQ(d(1, 0), 0);
  EXPECT_EQ(d(1, 1), 2);
}

TEST(Ordered, BilevelThresholdsFollowTheSeedMatrix) {
  // I on the cell's 5 levels: q = round(4·I). Pixel (x, y) is on when q > D(x mod 2, y mod 2).
  const LevelTable bilevel = LevelTable::linear(2);
  for (int q = 0; q <= 4; ++q) {
    const LevelFrame f = dither_flat(q / 4.0f, bilevel);
    int on = 0;
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) {
        const int expected = q > seed_matrix_2x2()(x % 2, y % 2) ? 1 : 0;
        EXPECT_EQ(f.at(x, y), expected) << "q=" << q << " at " << x << "," << y;
        on += f.at(x, y);
      }
    }
    EXPECT_EQ(on, 4 * q) << "a flat field of q/4 lights q of every 4 pixels";
  }
}

TEST(Ordered, FirstPixelToLightIsWhereDIsZero) {
  const LevelFrame f = dither_flat(0.25f, LevelTable::linear(2), 2);
  EXPECT_EQ(f.at(1, 0), 1);  // D(1,0) = 0
  EXPECT_EQ(f.at(0, 0) + f.at(0, 1) + f.at(1, 1), 0);
}

TEST(Ordered, ThresholdsSitAtMidpointsInLinearLight) {
  const LevelTable bilevel = LevelTable::linear(2);
  EXPECT_EQ(dither_flat(0.124f, bilevel, 2).at(1, 0), 0);
  EXPECT_EQ(dither_flat(0.126f, bilevel, 2).at(1, 0), 1);
}

TEST(Ordered, MultilevelDithersBetweenBracketingLevels) {
  const LevelTable four = LevelTable::linear(4);  // 0, 1/3, 2/3, 1
  // Halfway between level 1 and 2: half the pixels at 1, half at 2.
  const LevelFrame f = dither_flat(0.5f, four);
  int ones = 0, twos = 0;
  for (uint8_t v : f.samples()) {
    ones += v == 1;
    twos += v == 2;
  }
  EXPECT_EQ(ones, 8);
  EXPECT_EQ(twos, 8);
}

TEST(Ordered, SaturatesOutOfRangeIntensities) {
  const LevelTable bilevel = LevelTable::linear(2);
  const LevelFrame bright = dither_flat(7.0f, bilevel);
  const LevelFrame dark = dither_flat(-1.0f, bilevel);
  for (uint8_t v : bright.samples()) EXPECT_EQ(v, 1);
  for (uint8_t v : dark.samples()) EXPECT_EQ(v, 0);
}

TEST(Quantizer, CheckInputRejectsNanAndCountsSaturation) {
  Frame<float> f(3, 1, 1);
  f.samples() = {-0.5f, 0.5f, 2.0f};
  const InputStats s = check_input(f, LevelTable::linear(2));
  EXPECT_EQ(s.below_min, 1u);
  EXPECT_EQ(s.above_max, 1u);
  f.at(1, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(check_input(f, LevelTable::linear(2)), Error);
}

TEST(Quantizer, RegistryHasTheSeedMethod) {
  EXPECT_EQ(find_method("ordered2").name, "ordered2");
  EXPECT_THROW(find_method("nope"), Error);
}

}  // namespace
}  // namespace phosphor::quantize
