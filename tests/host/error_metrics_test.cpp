#include "host/metrics/error_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phosphor::metrics {
namespace {

TEST(Metrics, ToneBiasIsMeanLinearError) {
  Frame<float> original(2, 1, 1, 0.25f);
  Frame<float> shown(2, 1, 1);
  shown.at(1, 0) = 1.0f;
  EXPECT_DOUBLE_EQ(tone_bias(original, shown, LevelTable::linear(2)).value, 0.25);
}

TEST(Metrics, GaussianPsnrOfAPerfectCopyIsInfinite) {
  Frame<float> a(8, 8, 1, 0.5f);
  EXPECT_TRUE(std::isinf(gaussian_psnr(a, a, LevelTable::linear(2)).value));
}

TEST(Metrics, GaussianPsnrSeesThroughAFineCheckerboard) {
  // A 50% checkerboard blurred by sigma = 1 px is nearly flat 0.5: high PSNR against 0.5.
  Frame<float> flat(16, 16, 1, 0.5f), checker(16, 16, 1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) checker.at(x, y) = static_cast<float>((x + y) % 2);
  const double psnr = gaussian_psnr(flat, checker, LevelTable::linear(2)).value;
  EXPECT_GT(psnr, 30.0);
  Frame<float> black(16, 16, 1, 0.0f);
  EXPECT_LT(gaussian_psnr(flat, black, LevelTable::linear(2)).value, 7.0);
}

TEST(Metrics, DisplayedIntensityLooksUpTheTable) {
  LevelFrame l(2, 1, 1);
  l.at(1, 0) = 2;
  const Frame<float> d = displayed_intensity(l, LevelTable::logarithmic(3, 0.01));
  EXPECT_FLOAT_EQ(d.at(0, 0), 0.01f);
  EXPECT_FLOAT_EQ(d.at(1, 0), 1.0f);
}

}  // namespace
}  // namespace phosphor::metrics
