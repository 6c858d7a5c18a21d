// Quantizer methods: linear-intensity frame + the display's LevelTable → level numbers.
// Every method is one entry of the registry (`phosphor list methods`); every one is
// multilevel, works in linear light and accepts any LevelTable (any L, any spacing).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"
#include "host/quantize/dbs.h"

namespace phosphor::quantize {

struct Options {
  uint64_t seed = 1;  // for methods with random choices; output depends only on it
  int threads = 1;    // methods marked `threaded` give identical output for any count
  int dbs_passes = 8;           // DBS: at most this many passes per stage (warm-up, final)
  double dbs_budget_ms = 0.0;   // DBS: stop after the pass that crosses this time (0: none)
  int dbs_rounds = DbsPerturbation{}.rounds;  // DBS: perturb-and-re-descend rounds after the final stage
};

using MethodFn = std::function<LevelFrame(const Frame<float>&, const LevelTable&, const Options&)>;

struct Method {
  std::string name;
  std::string description;
  MethodFn run;
  std::string family = {};  // threshold, random, ordered, cell, error-diffusion, variable-diffusion, dbs
  bool seeded = false;    // output depends on Options::seed
  bool threaded = false;  // uses Options::threads (output identical for every count)
  // Device pixels per scene pixel along each axis: 1, or n for resolution-expanding
  // cells, whose output is n× the input in each direction.
  int expand = 1;
  std::string knob = {};  // the quality/time knob it honours, e.g. "dbs_passes", or empty
};

const std::vector<Method>& methods();
// Throws Error(kNotFound) listing the known names.
const Method& find_method(const std::string& name);

// What input checking found: intensities outside the display's range are saturated to
// it (the documented policy) and counted here, so the report can say so.
struct InputStats {
  size_t below_min = 0;  // pixels darker than I_0
  size_t above_max = 0;  // pixels brighter than I_{L-1}
};

// Checks a single-channel frame once before any method runs: NaN or infinity is an
// Error(kInvalidInput) naming the first bad pixel.
InputStats check_input(const Frame<float>& linear, const LevelTable& levels);

// For Method::expand > 1: the scene frame n× larger by pixel replication (what the
// expanded cells are compared against), and a frame cropped to the display's size.
template <typename T>
Frame<T> expand_nearest(const Frame<T>& f, int n) {
  Frame<T> out(f.width() * n, f.height() * n, f.channels());
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      for (int c = 0; c < f.channels(); ++c) out.at(x, y, c) = f.at(x / n, y / n, c);
    }
  }
  return out;
}
template <typename T>
Frame<T> crop(const Frame<T>& f, int width, int height) {
  if (f.width() == width && f.height() == height) return f;
  Frame<T> out(width, height, f.channels());
  for (int y = 0; y < height && y < f.height(); ++y) {
    for (int x = 0; x < width && x < f.width(); ++x) {
      for (int c = 0; c < f.channels(); ++c) out.at(x, y, c) = f.at(x, y, c);
    }
  }
  return out;
}

// Colour: one component per colour, as the seed says. Each channel of an interleaved
// frame is checked and quantized on its own with `method` (random methods get a
// different seed per channel so the channels' noise is not correlated), and the
// results interleaved again: the LevelFrame has the input's channel count.
LevelFrame quantize_channels(const Method& method, const Frame<float>& linear, const LevelTable& levels,
                             const Options& options, InputStats* stats = nullptr);
// The same with a LevelTable per channel (a colour display's components, e.g. RGB565's
// 32/64/32 levels): channel c against tables[c]; needs one table per channel.
LevelFrame quantize_channels(const Method& method, const Frame<float>& linear,
                             const std::vector<LevelTable>& tables, const Options& options,
                             InputStats* stats = nullptr);

}  // namespace phosphor::quantize
