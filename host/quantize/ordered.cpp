#include "host/quantize/ordered.h"

#include <algorithm>
#include <cmath>

namespace phosphor::quantize {

DitherMatrix seed_matrix_2x2() { return DitherMatrix{2, {3, 1, 0, 2}}; }

LevelFrame ordered_dither(const Frame<float>& linear, const LevelTable& levels,
                          const DitherMatrix& m) {
  LevelFrame out(linear.width(), linear.height(), 1);
  const int top = levels.levels() - 1;
  const double cells = static_cast<double>(m.n) * m.n;
  for (int y = 0; y < linear.height(); ++y) {
    const float* src = linear.row(y);
    uint8_t* dst = out.row(y);
    const int j = y % m.n;
    for (int x = 0; x < linear.width(); ++x) {
      const double v = std::clamp(static_cast<double>(src[x]), levels.min_intensity(),
                                  levels.max_intensity());
      const int k = std::min(levels.floor_level(v), top);
      if (k == top) {
        dst[x] = static_cast<uint8_t>(top);
        continue;
      }
      const double f = (v - levels[k]) / (levels[k + 1] - levels[k]);
      const int q = static_cast<int>(std::floor(f * cells + 0.5));
      dst[x] = static_cast<uint8_t>(q > m(x % m.n, j) ? k + 1 : k);
    }
  }
  return out;
}

}  // namespace phosphor::quantize
