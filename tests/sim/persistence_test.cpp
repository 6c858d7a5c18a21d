#include "sim/persistence.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phosphor::sim {
namespace {

TEST(Persistence, DecayPerFrameIsExpOfMinusDtOverTau) {
  EXPECT_NEAR(PhosphorPersistence(10.0, 1000.0 / 60).decay_per_frame(), 0.19, 0.005);
  EXPECT_NEAR(PhosphorPersistence(100.0, 1000.0 / 60).decay_per_frame(), 0.85, 0.005);
  EXPECT_EQ(PhosphorPersistence(0.0, 16.7).decay_per_frame(), 0.0);
}

TEST(Persistence, StateFollowsTheRecurrenceAndAStillPictureShowsItself) {
  PhosphorPersistence p(20.0, 1000.0 / 60);
  const double d = p.decay_per_frame();
  const Frame<float> lit(1, 1, 1, 0.5f);
  double l = 0;
  Frame<float> shown;
  for (int n = 0; n < 60; ++n) {
    shown = p.advance(lit);
    l = l * d + 0.5;  // L ← L·e^(−Δt/τ) + excitation
    EXPECT_NEAR(p.state().at(0, 0), l, 1e-5);
  }
  EXPECT_NEAR(shown.at(0, 0), 0.5, 1e-5) << "steady state: the frame's light equals the level";
}

TEST(Persistence, ASwitchedOffPixelLeavesATrailThatSumsToOneFrame) {
  PhosphorPersistence p(50.0, 1000.0 / 60);
  const double d = p.decay_per_frame();
  const Frame<float> dark(1, 1, 1, 0.0f);
  double total = p.advance(Frame<float>(1, 1, 1, 1.0f)).at(0, 0);
  EXPECT_NEAR(total, 1 - d, 1e-6);
  double previous = total;
  for (int n = 0; n < 200; ++n) {
    const double v = p.advance(dark).at(0, 0);
    EXPECT_LT(v, previous + 1e-9);
    if (n == 0) {
      EXPECT_NEAR(v / previous, d, 1e-5);
    }
    total += v;
    previous = v;
  }
  EXPECT_NEAR(total, 1.0, 1e-4) << "all the light of one excitation, spread over the following frames";
}

}  // namespace
}  // namespace phosphor::sim
