// Threshold and random dither: the two position-free methods. Plain thresholding takes
// the level nearest in linear light; random dither adds uniform noise of one level step
// before rounding, the noise drawn from a counter-based generator keyed by (seed, x, y),
// so the output depends on the seed only — never on thread count or visiting order.
#pragma once

#include <cstdint>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"

namespace phosphor::quantize {

// Nearest level in linear light: the threshold between I_k and I_{k+1} is their midpoint.
LevelFrame threshold_quantize(const Frame<float>& linear, const LevelTable& levels);

// k + [f > u], u uniform in [0, 1) per pixel: the same as adding dither noise uniform over
// one level step, and it keeps the expected intensity of every pixel equal to its input.
LevelFrame random_dither(const Frame<float>& linear, const LevelTable& levels, uint64_t seed);

// The generator: SplitMix64's finaliser over (seed, x, y) → uniform in [0, 1).
inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
inline uint64_t pixel_hash(uint64_t seed, uint64_t x, uint64_t y) {
  return mix64(mix64(seed * 0x9e3779b97f4a7c15ULL + 0x632be59bd9b4e019ULL) ^ (y << 32 | x));
}
inline float pixel_uniform(uint64_t seed, int x, int y) {
  return static_cast<float>(pixel_hash(seed, static_cast<uint32_t>(x), static_cast<uint32_t>(y)) >> 40) *
         (1.0f / 16777216.0f);
}

}  // namespace phosphor::quantize
