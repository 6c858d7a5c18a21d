#include "host/quantize/ordered.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(Ordered, BayerMatricesArePermutationsBuiltOnTheSeedMatrix) {
  EXPECT_EQ(bayer_matrix(2).values, seed_matrix_2x2().values);
  for (int n = 4; n <= 64; n *= 2) {
    const DitherMatrix m = bayer_matrix(n);
    ASSERT_EQ(m.n, n);
    EXPECT_TRUE(is_permutation_matrix(m)) << n;
    // Every 2×2 block's ranks, divided by (n/2)², follow the seed's D... and the coarse
    // structure repeats it: the four lowest ranks sit n/2 apart in the seed's order.
    const int h = n / 2;
    for (int r = 0; r < 4; ++r) {
      int found = 0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          if (m(i, j) == r) {
            EXPECT_EQ(seed_matrix_2x2()(i / h, j / h), r) << "n=" << n << " rank " << r;
            ++found;
          }
        }
      }
      EXPECT_EQ(found, 1);
    }
  }
  EXPECT_THROW(bayer_matrix(3), Error);
  EXPECT_THROW(bayer_matrix(128), Error);
}

TEST(Ordered, ClusteredAndDispersedMatricesArePermutations) {
  for (int n = 2; n <= 16; ++n) {
    EXPECT_TRUE(is_permutation_matrix(clustered_dot_matrix(n))) << n;
    EXPECT_TRUE(is_permutation_matrix(dispersed_matrix(n))) << n;
  }
}

TEST(Ordered, FlatFieldOnCellLevelsKeepsItsMeanOnANonUniformTable) {
  const LevelTable t = LevelTable::from_table({0.0, 0.05, 0.3, 1.0});
  const DitherMatrix m = bayer_matrix(8);
  for (int k = 0; k < 3; ++k) {
    for (int q = 0; q <= 64; q += 7) {
      const double v = t[k] + (t[k + 1] - t[k]) * q / 64.0;
      const LevelFrame f = ordered_dither(Frame<float>(64, 64, 1, static_cast<float>(v)), t, m);
      double mean = 0;
      for (uint8_t s : f.samples()) mean += t[s];
      mean /= f.samples().size();
      EXPECT_NEAR(mean, v, 1e-6) << "k=" << k << " q=" << q;
    }
  }
}

TEST(Ordered, AFlatFieldBetweenTonesGetsTheNearestOfTheMatrixsTones) {
  // The tone-bias bound of a 2x2 screen: a flat area can only show I_k + (q/4)·step, and
  // the centred thresholds pick the nearest q, so |bias| <= step/8 and no placement of
  // the four thresholds does better on every flat field.
  const LevelTable t = LevelTable::from_table({0.0, 0.05, 0.3, 1.0});
  const DitherMatrix d = seed_matrix_2x2();
  for (int k = 0; k < 3; ++k) {
    const double step = t[k + 1] - t[k];
    for (int i = 0; i <= 40; ++i) {
      const double f = i / 40.0;
      const double v = t[k] + step * f;
      const LevelFrame out = ordered_dither(Frame<float>(8, 8, 1, static_cast<float>(v)), t, d);
      double mean = 0;
      for (uint8_t s : out.samples()) mean += t[s];
      mean /= out.samples().size();
      const double nearest = t[k] + step * std::round(f * 4) / 4;
      if (std::abs(f * 4 - std::floor(f * 4) - 0.5) > 1e-3) EXPECT_NEAR(mean, nearest, 1e-6) << "k=" << k << " f=" << f;
      EXPECT_LE(std::abs(mean - v), step / 8 + 1e-6) << "k=" << k << " f=" << f;
    }
  }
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
