// Error diffusion: each pixel takes the level nearest to its intensity plus the error
// carried to it, and passes its own error on to unvisited neighbours with a kernel's
// weights. Everything happens in linear light, in 16.16 fixed point, against the
// display's LevelTable (any number of levels, any spacing). The input is saturated to
// [I_0, I_{L-1}] first, so an out-of-range pixel never feeds error that cannot be paid
// back ("no runaway error"), and NaN never reaches it (check_input rejects it).
#pragma once

#include <string>
#include <vector>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"

namespace phosphor::quantize {

enum class DiffusionKernel {
  kFloydSteinberg,      // Floyd & Steinberg 1976, 2 rows, /16
  kJarvisJudiceNinke,   // Jarvis, Judice & Ninke 1976, 3 rows, /48
  kStucki,              // Stucki 1981, 3 rows, /42
  kBurkes,              // Burkes 1988, 2 rows, /32
  kSierra3,             // Sierra 1989, 3 rows, /32
  kSierra2,             // Sierra two-row, /16
  kSierraLite,          // Sierra "2-4A" lite, /4
  kAtkinson,            // Atkinson (Apple), 3 rows, diffuses 6/8 of the error
};

enum class Scan { kRaster, kSerpentine };

struct DiffusionTap {
  int dx, dy, weight;
};

struct KernelInfo {
  const char* name;
  std::vector<DiffusionTap> taps;  // dx in scan direction; dy rows down
  int divisor;
  bool preserves_mean;  // weights sum to the divisor
};

KernelInfo kernel_info(DiffusionKernel kernel);

struct DiffusionOptions {
  DiffusionKernel kernel = DiffusionKernel::kFloydSteinberg;
  Scan scan = Scan::kRaster;
  // Raster scans run as a wavefront: row y starts once row y-1 is far enough ahead that
  // every error it will pass down is final. The output is bit-identical for any count.
  // Serpentine rows run in opposite directions, which a wavefront cannot overlap, so a
  // serpentine scan always uses one thread.
  int threads = 1;
};

LevelFrame error_diffusion(const Frame<float>& linear, const LevelTable& levels,
                           const DiffusionOptions& options);

}  // namespace phosphor::quantize
