// Pattern arrays wrapped around objects: planar, spherical and cylindrical mappings
// from a world position to texture coordinates (with the surface derivatives Pu, Pv a
// bump map needs), wrapped bilinear lookup, and Blinn's normal perturbation.
#pragma once

#include <glm/vec2.hpp>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>

#include "host/shade/scene.h"
#include "host/shade/simd_math.h"

// The lane routines pass 32-byte vectors; they are always inlined into the kernel's clones.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

// A Mapping with its axes made orthonormal once, so per-pixel work is a few dot products.
struct MappingBasis {
  Mapping::Kind kind = Mapping::Kind::kPlanar;
  glm::dvec3 origin{0.0};
  glm::dvec3 axis{0.0, 1.0, 0.0};
  glm::dvec3 a{1.0, 0.0, 0.0};  // u = 0 / +u direction
  glm::dvec3 b{0.0, 0.0, 1.0};  // axis × a
  glm::dvec2 scale{1.0};
  glm::dvec2 repeat{1.0};
  glm::dvec2 offset{0.0};
};
MappingBasis prepare_mapping(const Mapping& m);

// Texture coordinates of p and the world-space derivatives of the surface position
// with respect to u and v (zero where the mapping is singular: a pole, the axis).
struct UvFrame {
  glm::dvec2 uv{0.0};
  glm::dvec3 pu{0.0};
  glm::dvec3 pv{0.0};
};
glm::dvec2 map_uv(const MappingBasis& m, const glm::dvec3& p);
UvFrame map_uv_frame(const MappingBasis& m, const glm::dvec3& p);

// Blinn (1978): N' = N + (B_u·(N×P_v) − B_v·(N×P_u)) / |P_u×P_v|, renormalised; N is
// returned unchanged when the perturbation is zero or the frame is singular.
glm::dvec3 bump_normal(const glm::dvec3& n, const UvFrame& f, glm::dvec2 dbdudv);

// A w×h grey pattern from a generator: a checkerboard of `squares`×`squares` cells
// alternating low/high, or smooth value noise with `cells` lattice cells per side.
Texture checker_texture(std::string name, int size, int squares, float low, float high);
Texture noise_texture(std::string name, int size, int cells, uint32_t seed);

// Inline so that they are compiled into the shading kernel's per-instruction-set clones.
namespace texture_detail {
// The texel pair to interpolate between along an axis of n texels, for a coordinate x,
// and the weight of the second.
struct Axis {
  simd::V weight;
  int lo[simd::kLanes], hi[simd::kLanes];
};
PHOSPHOR_LANES_INLINE Axis axis_texels(simd::V x, int n) {
  simd::V f = x - simd::vfloor(x);
  f = simd::select(f < 1.0, f, simd::splat(0.0));  // floor rounding can give exactly 1; NaN gives 0
  // f·n − ½ lies in [−½, n − ½), so the low texel is −1 (wraps to the last) to n − 1.
  const simd::V c = f * static_cast<double>(n) - 0.5;
  const simd::V c0 = simd::vfloor(c);
  Axis a;
  a.weight = c - c0;
  for (int i = 0; i < simd::kLanes; ++i) {
    const int lo = static_cast<int>(c0[i]);
    a.lo[i] = lo >= 0 ? lo : n - 1;
    a.hi[i] = a.lo[i] + 1 < n ? a.lo[i] + 1 : 0;
  }
  return a;
}
}  // namespace texture_detail

// Wrapped bilinear lookup at kLanes texture coordinates (u, v) (one repeat = [0, 1)) of
// channels [first, first + count): out[k] gets channel first + k. Written as nested
// a + f·(b − a) so a constant texture returns its value exactly. Any u, v is safe (NaN
// and infinities wrap to 0).
PHOSPHOR_LANES_INLINE void sample(const Texture& t, simd::V u, simd::V v, int first, int count, simd::V* out) {
  const texture_detail::Axis x = texture_detail::axis_texels(u, t.width);
  const texture_detail::Axis y = texture_detail::axis_texels(v, t.height);
  const size_t ch = static_cast<size_t>(t.channels);
  const float* texels = t.texels.data();
  for (int k = 0; k < count; ++k) {
    simd::V a, b, c, d;  // (x0, y0), (x1, y0), (x0, y1), (x1, y1)
    for (int i = 0; i < simd::kLanes; ++i) {
      const size_t row0 = static_cast<size_t>(y.lo[i]) * t.width, row1 = static_cast<size_t>(y.hi[i]) * t.width;
      const size_t c0 = static_cast<size_t>(first + k);
      a[i] = texels[(row0 + x.lo[i]) * ch + c0];
      b[i] = texels[(row0 + x.hi[i]) * ch + c0];
      c[i] = texels[(row1 + x.lo[i]) * ch + c0];
      d[i] = texels[(row1 + x.hi[i]) * ch + c0];
    }
    const simd::V top = a + x.weight * (b - a), bottom = c + x.weight * (d - c);
    out[k] = top + y.weight * (bottom - top);
  }
}

// dB/du and dB/dv of channel 0 at kLanes points by central differences one texel apart.
PHOSPHOR_LANES_INLINE void gradient(const Texture& t, simd::V u, simd::V v, simd::V out[2]) {
  const double du = 1.0 / t.width, dv = 1.0 / t.height;
  simd::V right, left, down, up;
  sample(t, u + du, v, 0, 1, &right);
  sample(t, u - du, v, 0, 1, &left);
  sample(t, u, v + dv, 0, 1, &down);
  sample(t, u, v - dv, 0, 1, &up);
  out[0] = (right - left) / (2 * du);
  out[1] = (down - up) / (2 * dv);
}

}  // namespace phosphor::shade

#pragma GCC diagnostic pop
