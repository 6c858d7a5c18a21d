// The input of the quantizer benchmarks: a smooth image with fine detail, in linear light,
// and the level sets the reference measures (bilevel; four levels evenly spaced in sRGB
// codes). quantize_bench times phosphor on it; peers.sh gives the peers the same frame.
#pragma once

#include <algorithm>
#include <cmath>

#include "driver/frame.h"
#include "driver/level_table.h"
#include "io/srgb.h"

namespace phosphor::quantize {

inline Frame<float> bench_frame(int size) {
  Frame<float> f(size, size, 1);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = static_cast<double>(x) / size, v = static_cast<double>(y) / size;
      const double smooth = 0.5 + 0.4 * std::sin(6.0 * u + 2.0 * v) * std::cos(5.0 * v);
      const double detail = 0.08 * std::sin(x * 0.9) * std::sin(y * 1.3);
      f.at(x, y) = static_cast<float>(std::clamp(smooth + detail, 0.0, 1.0));
    }
  }
  return f;
}

// Bilevel, or four levels at sRGB codes 0, 85, 170, 255 (linear 0, 0.091, 0.402, 1).
inline LevelTable bench_levels(int levels) {
  if (levels == 2) return LevelTable::linear(2);
  return LevelTable::from_table({0.0, srgb_to_linear(85 / 255.0), srgb_to_linear(170 / 255.0), 1.0});
}

}  // namespace phosphor::quantize
