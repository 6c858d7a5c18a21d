// Quantizer methods: linear-intensity frame + the display's LevelTable → level numbers.
// Every method is one entry of the registry (`phosphor list methods`).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"

namespace phosphor::quantize {

struct Options {
  uint64_t seed = 1;  // for methods with random choices; output depends only on it
  int threads = 1;
};

using MethodFn = std::function<LevelFrame(const Frame<float>&, const LevelTable&, const Options&)>;

struct Method {
  std::string name;
  std::string description;
  MethodFn run;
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

}  // namespace phosphor::quantize
