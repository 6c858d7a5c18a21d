#include "host/quantize/random_dither.h"

#include "host/quantize/level_map.h"

namespace phosphor::quantize {

LevelFrame threshold_quantize(const Frame<float>& linear, const LevelTable& levels) {
  LevelFrame out(linear.width(), linear.height(), 1);
  const LevelMap map(levels);
  for (int y = 0; y < linear.height(); ++y) {
    const float* src = linear.row(y);
    uint8_t* dst = out.row(y);
    for (int x = 0; x < linear.width(); ++x) dst[x] = static_cast<uint8_t>(map.nearest(src[x]));
  }
  return out;
}

LevelFrame random_dither(const Frame<float>& linear, const LevelTable& levels, uint64_t seed) {
  LevelFrame out(linear.width(), linear.height(), 1);
  const LevelMap map(levels);
  for (int y = 0; y < linear.height(); ++y) {
    const float* src = linear.row(y);
    uint8_t* dst = out.row(y);
    for (int x = 0; x < linear.width(); ++x) {
      int k;
      float f;
      map.bracket(src[x], k, f);
      dst[x] = static_cast<uint8_t>(k + (f > pixel_uniform(seed, x, y) ? 1 : 0));
    }
  }
  return out;
}

}  // namespace phosphor::quantize
