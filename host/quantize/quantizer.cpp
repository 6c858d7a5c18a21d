#include "host/quantize/quantizer.h"

#include <cmath>

#include "driver/error.h"
#include "host/quantize/ordered.h"

namespace phosphor::quantize {

namespace {
std::vector<Method> make_methods() {
  return {
      Method{"ordered2", "ordered dither with the seed's 2x2 matrix D = [[3,1],[0,2]]",
             [](const Frame<float>& f, const LevelTable& l, const Options&) {
               return ordered_dither(f, l, seed_matrix_2x2());
             }},
  };
}
}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> all = make_methods();
  return all;
}

const Method& find_method(const std::string& name) {
  for (const auto& m : methods()) {
    if (m.name == name) return m;
  }
  std::string known;
  for (const auto& m : methods()) known += (known.empty() ? "" : ", ") + m.name;
  throw Error(ErrorCode::kNotFound, "unknown method '" + name + "'; known methods: " + known +
                                        " (see 'phosphor list methods')");
}

InputStats check_input(const Frame<float>& linear, const LevelTable& levels) {
  if (linear.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, "quantizer input has " + std::to_string(linear.channels()) +
                                              " channels; convert to one intensity channel first");
  }
  InputStats stats;
  const float lo = static_cast<float>(levels.min_intensity());
  const float hi = static_cast<float>(levels.max_intensity());
  for (int y = 0; y < linear.height(); ++y) {
    const float* row = linear.row(y);
    for (int x = 0; x < linear.width(); ++x) {
      const float v = row[x];
      if (!std::isfinite(v)) {
        throw Error(ErrorCode::kInvalidInput,
                    "intensity at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                        ") is NaN or infinite; fix the scene or image that produced it");
      }
      stats.below_min += v < lo;
      stats.above_max += v > hi;
    }
  }
  return stats;
}

}  // namespace phosphor::quantize
