// sRGB transfer curve: encoded images are decoded to linear light at the edge and
// linear frames are encoded only when written for a person to look at.
#pragma once

#include <cmath>
#include <cstdint>

namespace phosphor {

inline double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

inline double linear_to_srgb(double v) {
  if (!(v > 0.0)) return 0.0;
  if (v >= 1.0) return 1.0;
  return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

// Linear [0,1] to an 8-bit sRGB code, rounded to nearest.
inline uint8_t linear_to_srgb8(double v) {
  return static_cast<uint8_t>(std::lround(linear_to_srgb(v) * 255.0));
}

}  // namespace phosphor
