// Direct binary search (Analoui & Allebach 1992; the efficient form with the
// autocorrelation c_pp and cross-correlation c_pe of Lieberman & Allebach 1997): start
// from a blue-noise screen, then visit every pixel and try toggling it to a neighbouring
// level and swapping it with each of its 8 neighbours; keep the change that lowers the
// perceived error E = Σ (p * (y − x))² the most, p the Näsänen PSF at the viewing
// condition. Each accepted change updates c_pe = c_pp * (y − x) locally. Passes repeat
// until fewer than 0.05 % of pixels change, a pass limit, or a time budget.
// Multilevel: toggles go to the adjacent levels; swaps exchange two pixels' levels.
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

struct DbsOptions {
  DbsStart start = DbsStart::kBlueNoise;
  metrics::ViewingCondition viewing;  // the eye model DBS optimises for (S = 3000)
  int max_passes = 8;
  double budget_ms = 0.0;            // stop after the pass that crosses it (0: none)
  double stop_fraction = 0.0005;     // stop when fewer pixels than this change in a pass
};

struct DbsStats {
  int passes = 0;
  std::vector<size_t> changes;     // accepted changes per pass
  std::vector<double> error;       // E / N after each pass (index 0: the initial screen)
};

LevelFrame direct_binary_search(const Frame<float>& linear, const LevelTable& levels, const DbsOptions& options,
                                DbsStats* stats = nullptr);

}  // namespace phosphor::quantize
