#include "host/quantize/dbs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "driver/error.h"
#include "host/metrics/error_metrics.h"
#include "host/metrics/vision_filter.h"
#include "host/quantize/blue_noise.h"
#include "host/quantize/error_diffusion.h"
#include "host/quantize/ordered.h"

namespace phosphor::quantize {
namespace {

Frame<float> smooth_image(int w, int h) {
  Frame<float> f(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double r = std::hypot(x - w * 0.4, y - h * 0.6) / w;
      f.at(x, y) = static_cast<float>(0.5 + 0.45 * std::cos(6.0 * r) * (1.0 - 0.5 * x / w));
    }
  }
  return f;
}

// E / N as DBS defines it, computed directly: Σ (p * (y − x))² over every pixel the
// filtered error reaches (the error is zero outside the frame), p the sampled Näsänen PSF,
// x the input saturated to the levels' range.
double search_error(const Frame<float>& original, const LevelFrame& levels, const LevelTable& t,
                    const metrics::ViewingCondition& viewing) {
  const metrics::Psf p = metrics::nasanen_psf(viewing);
  const int w = original.width(), h = original.height(), r = p.radius;
  const std::vector<double>& intensity = t.intensities();
  double sum = 0;
  for (int y = -r; y < h + r; ++y) {
    for (int x = -r; x < w + r; ++x) {
      double filtered = 0;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= w || v >= h) continue;
          const double target = std::clamp<double>(original.at(u, v), intensity.front(), intensity.back());
          filtered += p.at(dx, dy) * (static_cast<double>(static_cast<float>(intensity[levels.at(u, v)])) - target);
        }
      }
      sum += filtered * filtered;
    }
  }
  return sum / (static_cast<double>(w) * h);
}

double hvs(const Frame<float>& original, const LevelFrame& levels, const LevelTable& t) {
  return metrics::hvs_psnr(original, metrics::displayed_intensity(levels, t), t).value;
}

TEST(Dbs, EachPassLowersThePerceivedErrorAndBeatsItsStartAndFloydSteinberg) {
  const Frame<float> image = smooth_image(96, 96);
  for (const LevelTable& t : {LevelTable::linear(2), LevelTable::from_table({0.0, 0.1, 0.4, 1.0})}) {
    DbsStats stats;
    DbsOptions o;
    const LevelFrame out = direct_binary_search(image, t, o, &stats);
    ASSERT_GE(stats.warmup_passes, 1);
    ASSERT_GE(stats.passes - stats.warmup_passes, 1);
    // Two stages, each with its own start entry, one entry per pass, then one per
    // perturbation round.
    ASSERT_EQ(stats.perturbations_kept.size(), static_cast<size_t>(o.perturbation.rounds));
    ASSERT_EQ(stats.error.size(), static_cast<size_t>(stats.passes) + 2 + stats.perturbations_kept.size());
    const size_t final_start = static_cast<size_t>(stats.warmup_passes) + 1;
    for (size_t i = 1; i < stats.error.size(); ++i) {
      if (i == final_start) continue;  // the final stage measures with another PSF
      EXPECT_LT(stats.error[i], stats.error[i - 1]) << "entry " << i << ", levels " << t.levels();
    }
    const double start = hvs(image, ordered_dither(image, t, gaussian_blue_noise_64()), t);
    const double fs = hvs(image, error_diffusion(image, t, {}), t);
    const double dbs = hvs(image, out, t);
    EXPECT_GT(dbs, start + 2.0) << "levels " << t.levels();
    EXPECT_GT(dbs, fs) << "levels " << t.levels();
  }
}

TEST(Dbs, TheWarmUpStageReachesALowerErrorThanOneStage) {
  const Frame<float> image = smooth_image(128, 128);
  for (const LevelTable& t : {LevelTable::linear(2), LevelTable::from_table({0.0, 0.1, 0.4, 1.0})}) {
    DbsOptions single;
    single.warmup_ratio = 0;
    DbsStats one;
    const double plain = hvs(image, direct_binary_search(image, t, single, &one), t);
    EXPECT_EQ(one.warmup_passes, 0);
    const double staged = hvs(image, direct_binary_search(image, t, DbsOptions{}), t);
    EXPECT_GT(staged, plain) << "levels " << t.levels();
  }
}

TEST(Dbs, TheTimeBudgetStopsEachStageAfterOnePass) {
  const Frame<float> image = smooth_image(48, 48);
  DbsOptions o;
  o.budget_ms = 1e-6;  // crossed by the first pass of each stage
  o.perturbation.rounds = 5;
  DbsStats stats;
  direct_binary_search(image, LevelTable::linear(2), o, &stats);
  EXPECT_EQ(stats.warmup_passes, 1);
  EXPECT_EQ(stats.passes, 2);
  EXPECT_TRUE(stats.perturbations_kept.empty());  // no time left for them
}

// Each perturbation round keeps only tiles whose exact error change is negative, so the
// error falls round by round, below the converged search's; the kicks come from a hash
// of the round and tile, so two runs give the same halftone.
TEST(Dbs, PerturbationRoundsLowerTheErrorBelowTheConvergedSearchDeterministically) {
  const Frame<float> image = smooth_image(56, 48);
  for (const LevelTable& t : {LevelTable::linear(2), LevelTable::from_table({0.0, 0.1, 0.4, 1.0})}) {
    DbsOptions none;
    none.perturbation.rounds = 0;
    none.max_passes = 30;  // converged: fewer than 0.05 % of the pixels change in its last pass
    DbsStats converged;
    const LevelFrame plain = direct_binary_search(image, t, none, &converged);
    ASSERT_LT(converged.changes.back(), 0.0005 * 56 * 48) << "levels " << t.levels();

    DbsOptions o = none;
    o.perturbation.rounds = 3;
    DbsStats stats;
    const LevelFrame perturbed = direct_binary_search(image, t, o, &stats);
    ASSERT_EQ(stats.perturbations_kept.size(), 3u);
    const size_t first_round = stats.error.size() - 3;
    EXPECT_DOUBLE_EQ(stats.error[first_round - 1], converged.error.back()) << "the same search before the rounds";
    for (size_t i = first_round; i < stats.error.size(); ++i) {
      EXPECT_GT(stats.perturbations_kept[i - first_round], 0u) << "round " << i - first_round;
      EXPECT_LT(stats.error[i], stats.error[i - 1]) << "round " << i - first_round << ", levels " << t.levels();
    }
    EXPECT_GT(hvs(image, perturbed, t), hvs(image, plain, t)) << "levels " << t.levels();
    EXPECT_EQ(direct_binary_search(image, t, o), perturbed) << "levels " << t.levels();
  }
}

// A trial runs on a copy of the pixels it can reach and, when kept, is written back with
// its moves replayed onto the frame's c_pe: the error the search tracks through the rounds
// is the error of the halftone it returns, on frames that are and are not a whole number
// of tiles and with tiles wider than a block of the update.
TEST(Dbs, TheErrorTrackedThroughThePerturbationRoundsIsTheErrorOfTheResult) {
  for (const auto& [w, h] : {std::pair{56, 48}, std::pair{45, 37}}) {
    const Frame<float> image = smooth_image(w, h);
    for (const LevelTable& t : {LevelTable::linear(2), LevelTable::from_table({0.0, 0.1, 0.4, 1.0})}) {
      for (int tile : {4, 9}) {
        DbsOptions o;
        o.perturbation.rounds = 3;
        o.perturbation.tile = tile;
        DbsStats stats;
        const LevelFrame out = direct_binary_search(image, t, o, &stats);
        const double exact = search_error(image, out, t, o.viewing);
        EXPECT_NEAR(stats.error.back(), exact, 1e-4 * exact)
            << w << "x" << h << ", levels " << t.levels() << ", tile " << tile;
      }
    }
  }
}

// The tile grid is shifted each round and clipped at the edges: every tile size, frames
// narrower than a tile or than the PSF, and one-pixel frames stay in bounds (the ASan
// build runs this) and end no worse than they started.
TEST(Dbs, PerturbationHandlesTilesLargerThanTheFrameAndTinyFrames) {
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{3, 17}, std::pair{17, 2}, std::pair{40, 9}}) {
    const Frame<float> image = smooth_image(w, h);
    for (int tile : {1, 4, 7, 64}) {
      DbsOptions o;
      o.perturbation.rounds = 2;
      o.perturbation.tile = tile;
      o.perturbation.margin = 2;
      DbsStats stats;
      const LevelFrame out = direct_binary_search(image, LevelTable::linear(2), o, &stats);
      ASSERT_EQ(out.width(), w);
      ASSERT_EQ(out.height(), h);
      ASSERT_EQ(stats.perturbations_kept.size(), 2u);
      EXPECT_LE(stats.error.back(), stats.error[stats.error.size() - 3] + 1e-12) << w << "x" << h << " tile " << tile;
    }
  }
}

TEST(Dbs, FlatFieldKeepsItsMeanAndPassesAreAKnob) {
  const LevelTable t = LevelTable::linear(2);
  const Frame<float> flat(64, 64, 1, 0.3f);
  DbsOptions o;
  const LevelFrame out = direct_binary_search(flat, t, o);
  double mean = 0;
  for (uint8_t s : out.samples()) mean += s;
  EXPECT_NEAR(mean / out.samples().size(), 0.3, 1e-3);
  DbsStats one;
  o.max_passes = 1;
  direct_binary_search(flat, t, o, &one);
  EXPECT_EQ(one.passes, 2);  // one per stage
  EXPECT_EQ(one.warmup_passes, 1);
}

TEST(BlueNoise, VoidAndClusterIsAPermutationWithNoLowFrequencyClumps) {
  const DitherMatrix& m = blue_noise_64();
  ASSERT_EQ(m.n, 64);
  EXPECT_TRUE(is_permutation_matrix(m));
  EXPECT_EQ(void_and_cluster(16, 1.5, 3).values, void_and_cluster(16, 1.5, 3).values);
  // At 1/16 coverage the set pixels are spread out: every 8×8 tile of the torus holds
  // between 1 and 8 of the 256 (white noise would often give 0 or more).
  for (int ty = 0; ty < 8; ++ty) {
    for (int tx = 0; tx < 8; ++tx) {
      int count = 0;
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) count += m(tx * 8 + x, ty * 8 + y) < 256;
      }
      EXPECT_GE(count, 1);
      EXPECT_LE(count, 8);
    }
  }
}

TEST(Dbs, PerturbationSettingsOutsideTheirRangesAreRejected) {
  const Frame<float> image = smooth_image(8, 8);
  for (int which = 0; which < 6; ++which) {
    DbsOptions o;
    if (which == 0) o.perturbation.rounds = -1;
    if (which == 5) o.perturbation.rounds = kMaxDbsRounds + 1;
    if (which == 1) o.perturbation.tile = 0;
    if (which == 2) o.perturbation.kicks = o.perturbation.tile * o.perturbation.tile + 1;
    if (which == 3) o.perturbation.descents = -1;
    if (which == 4) o.perturbation.margin = 65;
    try {
      direct_binary_search(image, LevelTable::linear(2), o);
      ADD_FAILURE() << "setting " << which << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::kInvalidInput);
      EXPECT_NE(std::string(e.what()).find("DBS perturbation"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace phosphor::quantize
