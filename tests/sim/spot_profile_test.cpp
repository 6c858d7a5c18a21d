#include "sim/spot_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driver/error.h"

namespace phosphor::sim {
namespace {

TEST(SpotProfile, AFlatFieldShowsItsOwnLuminanceAtPixelCentres) {
  const Frame<float> flat(12, 12, 1, 0.6f);
  const Frame<float> out = spread_spots(flat, 3, 0.5);
  ASSERT_EQ(out.width(), 36);
  // Sample (3·6 + 1) sits at the centre of pixel 6 (scale 3: samples at 1/6, 1/2, 5/6).
  EXPECT_NEAR(out.at(19, 19), 0.6, 1e-5);
}

TEST(SpotProfile, ALonePixelIsAGaussianOfTheGivenSigma) {
  const double sigma = 0.8;
  Frame<float> one(15, 15, 1, 0.0f);
  one.at(7, 7) = 1.0f;
  const int scale = 5;
  const Frame<float> out = spread_spots(one, scale, sigma);
  const double peak = out.at(7 * scale + 2, 7 * scale + 2);
  EXPECT_NEAR(peak, lone_spot_peak(sigma), 1e-6);
  // One pitch to the right: exp(−1/2σ²) of the peak.
  EXPECT_NEAR(out.at(8 * scale + 2, 7 * scale + 2) / peak, std::exp(-1.0 / (2 * sigma * sigma)), 1e-5);
  // Light is conserved: the picture's total equals the spot's integral 2πσ²·peak (per pitch²).
  double total = 0;
  for (float v : out.samples()) total += v;
  EXPECT_NEAR(total / (scale * scale), 2 * M_PI * sigma * sigma * peak, 1e-3);
}

TEST(SpotProfile, NeighboursAddInLinearLight) {
  const double sigma = 0.5;  // pitch = 2σ: the resolution limit
  Frame<float> a(9, 3, 1, 0.0f), b(9, 3, 1, 0.0f), both(9, 3, 1, 0.0f);
  a.at(4, 1) = 1.0f;
  b.at(5, 1) = 1.0f;
  both.at(4, 1) = both.at(5, 1) = 1.0f;
  const int scale = 2;
  const Frame<float> sa = spread_spots(a, scale, sigma), sb = spread_spots(b, scale, sigma),
                     s2 = spread_spots(both, scale, sigma);
  for (size_t i = 0; i < s2.samples().size(); ++i) {
    EXPECT_NEAR(s2.samples()[i], sa.samples()[i] + sb.samples()[i], 1e-6);
  }
  // At a lit pixel's centre: its own peak plus its neighbour's spot one pitch away.
  const Frame<float> centres = spread_spots(both, 1, sigma);
  EXPECT_NEAR(centres.at(4, 1), lone_spot_peak(sigma) * (1 + std::exp(-1.0 / (2 * sigma * sigma))), 1e-6);
}

TEST(SpotProfile, RejectsBadSigma) {
  EXPECT_THROW(spread_spots(Frame<float>(2, 2, 1), 2, 0.0), Error);
  EXPECT_THROW(spread_spots(Frame<float>(2, 2, 1), 2, 20.0), Error);
}

}  // namespace
}  // namespace phosphor::sim
