#include "sim/spot_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driver/error.h"

namespace phosphor::sim {
namespace {

TEST(SpotProfile, AFlatFieldKeepsItsMeanLuminance) {
  for (double sigma : {0.3, 0.45, 0.8}) {
    const Frame<float> flat(20, 20, 1, 0.6f);
    const int scale = 4;
    const Frame<float> out = spread_spots(flat, scale, sigma);
    ASSERT_EQ(out.width(), 80);
    double mean = 0;  // one interior pixel's samples, away from the screen edge
    for (int y = 40; y < 44; ++y)
      for (int x = 40; x < 44; ++x) mean += out.at(x, y);
    EXPECT_NEAR(mean / 16, 0.6, 1e-5) << "sigma " << sigma;
  }
  // σ = 0.45: brighter at the centres than between them, the scan-line ripple.
  const Frame<float> out = spread_spots(Frame<float>(20, 20, 1, 1.0f), 5, 0.45);
  EXPECT_GT(out.at(52, 52), 1.0f);  // a pixel centre (scale 5: sample 2 of 5)
  EXPECT_LT(out.at(50, 50), 1.0f);  // near a pixel corner
}

TEST(SpotProfile, ALonePixelIsAGaussianOfTheGivenSigma) {
  const double sigma = 0.8;
  Frame<float> one(15, 15, 1, 0.0f);
  one.at(7, 7) = 1.0f;
  const int scale = 5;
  const Frame<float> out = spread_spots(one, scale, sigma);
  const double peak = out.at(7 * scale + 2, 7 * scale + 2);
  EXPECT_NEAR(peak, spot_peak(sigma, scale), 1e-6);
  EXPECT_NEAR(peak, 1.0 / (2 * M_PI * sigma * sigma), 1e-3);
  // One pitch to the right: exp(−1/2σ²) of the peak.
  EXPECT_NEAR(out.at(8 * scale + 2, 7 * scale + 2) / peak, std::exp(-1.0 / (2 * sigma * sigma)), 1e-5);
  // Light is conserved: the samples add up to one pitch² of luminance 1.
  double total = 0;
  for (float v : out.samples()) total += v;
  EXPECT_NEAR(total / (scale * scale), 1.0, 1e-4);
}

TEST(SpotProfile, NeighboursAddInLinearLight) {
  const double sigma = 0.5;  // pitch = 2σ: the resolution limit
  Frame<float> a(9, 3, 1, 0.0f), b(9, 3, 1, 0.0f), both(9, 3, 1, 0.0f);
  a.at(4, 1) = 1.0f;
  b.at(5, 1) = 1.0f;
  both.at(4, 1) = both.at(5, 1) = 1.0f;
  const int scale = 3;
  const Frame<float> sa = spread_spots(a, scale, sigma), sb = spread_spots(b, scale, sigma),
                     s2 = spread_spots(both, scale, sigma);
  for (size_t i = 0; i < s2.samples().size(); ++i) {
    EXPECT_NEAR(s2.samples()[i], sa.samples()[i] + sb.samples()[i], 1e-6);
  }
  // At a lit pixel's centre: its own peak plus its neighbour's spot one pitch away.
  EXPECT_NEAR(s2.at(4 * scale + 1, 4), spot_peak(sigma, scale) * (1 + std::exp(-1.0 / (2 * sigma * sigma))), 1e-6);
}

TEST(SpotProfile, RejectsBadSigma) {
  EXPECT_THROW(spread_spots(Frame<float>(2, 2, 1), 2, 0.0), Error);
  EXPECT_THROW(spread_spots(Frame<float>(2, 2, 1), 2, 20.0), Error);
}

}  // namespace
}  // namespace phosphor::sim
