// Direct binary search (Analoui & Allebach 1992; the efficient form with the
// autocorrelation c_pp and cross-correlation c_pe of Lieberman & Allebach 1997): start
// from a blue-noise screen, then visit every pixel and try toggling it to a neighbouring
// level and swapping it with each of its 8 neighbours; keep the change that lowers the
// perceived error E = Σ (p * (y − x))² the most, p the Näsänen PSF at the viewing
// condition. Each accepted change updates c_pe = c_pp * (y − x) locally. Passes repeat
// until fewer than 0.05 % of pixels change, a pass limit, or a time budget.
// Multilevel: toggles go to the adjacent levels; swaps exchange two pixels' levels.
//
// Coarse to fine: a search from a screen settles in a local minimum close to it (more
// passes or wider swaps do not leave it). Searching first for a nearer viewer (S scaled
// by `warmup_ratio`, a narrower PSF that weighs fine detail and edges more) and then for
// the declared viewer reaches a lower minimum of the declared viewer's error: measured
// on the reference images, +0.4 dB bilevel and +0.8 dB on four levels (docs/quantize.md).
//
// Iterated local search: the final stage's minimum is then perturbed tile by tile — a
// few pixels of a tile toggled, the search re-run over the tile and a margin — and a
// tile's result is kept only where the exact change of E is negative, else discarded (the
// trial runs on a copy of the tile's neighbourhood, so discarding costs nothing). This
// escapes minima that no single toggle or swap leaves (docs/quantize.md has the gain
// per round). The kicked pixels come from a counter-based hash, so the output is
// deterministic.
#pragma once

#include <vector>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"
#include "host/metrics/vision_filter.h"

namespace phosphor::quantize {

enum class DbsStart {
  kBlueNoise,       // the 64×64 void-and-cluster screen: isotropic, no inherited structure
  kFloydSteinberg,  // FS raster: a lower starting error, but FS's own textures
};

// A round costs about a third of the search before it and gains less than the one before;
// the bound keeps a mistyped count from running for hours on a large frame.
inline constexpr int kMaxDbsRounds = 64;

struct DbsPerturbation {
  int rounds = 2;    // rounds over the image after the final stage converged (0: none)
  int tile = 4;      // tiles of tile × tile pixels, the grid shifted each round
  int kicks = 1;     // pixels toggled per tile
  int descents = 3;  // at most this many search passes over the tile and its margin
  int margin = 1;    // pixels around the tile the re-descent may change
};

struct DbsOptions {
  DbsStart start = DbsStart::kBlueNoise;
  metrics::ViewingCondition viewing;  // the eye model DBS optimises for (S = 3000)
  // The warm-up stage searches for S·warmup_ratio first; 0 (or 1) skips it.
  double warmup_ratio = 2.0 / 3.0;
  int max_passes = 8;                // per stage
  double budget_ms = 0.0;            // stop after the pass that crosses it (0: none), both stages together
  double stop_fraction = 0.0005;     // a stage ends when fewer pixels than this change in a pass
  DbsPerturbation perturbation;      // after the final stage; the budget stops it too
};

struct DbsStats {
  int passes = 0;                  // both stages
  int warmup_passes = 0;           // of which in the warm-up stage
  std::vector<size_t> changes;     // accepted changes per pass
  // E / N under the PSF the stage optimises: index 0 the start, then after each pass;
  // the final stage's own start follows the warm-up passes (warmup_passes + 1 entries first).
  // then one entry per perturbation round.
  std::vector<double> error;
  std::vector<size_t> perturbations_kept;  // tiles kept per perturbation round
};

LevelFrame direct_binary_search(const Frame<float>& linear, const LevelTable& levels, const DbsOptions& options,
                                DbsStats* stats = nullptr);

}  // namespace phosphor::quantize
