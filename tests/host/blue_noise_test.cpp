#include "host/quantize/blue_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driver/error.h"
#include "host/metrics/error_metrics.h"

namespace phosphor::quantize {
namespace {

// The error the eye sees (S = 3000) in flat fields of 32 tones, each a 64×64 tile of the
// mask, pooled as one mean square: what a mask built for that eye should keep low.
double flat_field_hvs_psnr(const DitherMatrix& m) {
  const LevelTable t = LevelTable::linear(2);
  double mse = 0;
  for (int i = 0; i < 32; ++i) {
    const Frame<float> flat(64, 64, 1, (i + 0.5f) / 32);
    const Frame<float> shown = metrics::displayed_intensity(ordered_dither(flat, t, m), t);
    mse += std::pow(10.0, -metrics::hvs_psnr(flat, shown, t).value / 10) / 32;
  }
  return 10 * std::log10(1 / mse);
}

TEST(BlueNoise, TheEyeFilteredMaskIsADeterministicPermutationPreservingTheMean) {
  const DitherMatrix& m = blue_noise_64();
  ASSERT_EQ(m.n, 64);
  EXPECT_TRUE(is_permutation_matrix(m));
  EXPECT_EQ(m.values, void_and_cluster_for_eye(64, {}, 1).values);
  EXPECT_NE(void_and_cluster_for_eye(16, {}, 1).values, void_and_cluster_for_eye(16, {}, 2).values);
  // Thresholds at (D + ½)/n²: a flat field of k/n² lights exactly k pixels of every tile.
  const LevelTable t = LevelTable::linear(2);
  for (int k : {1, 410, 2048, 4000}) {
    const LevelFrame out = ordered_dither(Frame<float>(128, 64, 1, k / 4096.0f), t, m);
    int lit = 0;
    for (uint8_t v : out.samples()) lit += v;
    EXPECT_EQ(lit, 2 * k) << k;
  }
}

TEST(BlueNoise, AMaskBuiltForTheEyeLeavesTheEyeLessErrorThanTheGaussianOne) {
  const double eye = flat_field_hvs_psnr(void_and_cluster_for_eye(32, {}, 1));
  const double gaussian = flat_field_hvs_psnr(void_and_cluster(32, 1.5, 1));
  EXPECT_GT(eye, gaussian + 0.1) << eye << " vs " << gaussian;
}

TEST(BlueNoise, BadSizesAndFiltersAreNamedErrors) {
  EXPECT_THROW(void_and_cluster(3), Error);
  EXPECT_THROW(void_and_cluster_for_eye(257, {}), Error);
  EXPECT_THROW(void_and_cluster(16, 0.0), Error);
  EXPECT_THROW(void_and_cluster_for_eye(16, {-1.0}), Error);
}

}  // namespace
}  // namespace phosphor::quantize
