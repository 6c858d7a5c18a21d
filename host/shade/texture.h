// Pattern arrays wrapped around objects: planar, spherical and cylindrical mappings
// from world positions to texture coordinates (with the surface derivatives Pu, Pv a
// bump map needs), wrapped bilinear lookup, and Blinn's normal perturbation, all on
// kLanes points at a time (simd_math.h).
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <numbers>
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
  // Wrapped in lanes, then converted (exact: small integers).
  const simd::V lo = simd::select(c0 >= 0.0, c0, simd::splat(n - 1.0));
  const simd::V hi = simd::select(lo + 1.0 < n, lo + 1.0, simd::splat(0.0));
  for (int i = 0; i < simd::kLanes; ++i) a.lo[i] = static_cast<int>(lo[i]), a.hi[i] = static_cast<int>(hi[i]);
  return a;
}

PHOSPHOR_LANES_INLINE simd::V dot(const simd::V d[3], const glm::dvec3& a) { return (d[0] * a.x + d[1] * a.y) + d[2] * a.z; }

// The mapping's (u, v) at p, and with kFrame the derivatives pu = ∂P/∂u, pv = ∂P/∂v.
template <bool kFrame>
PHOSPHOR_LANES_INLINE void map(const MappingBasis& m, const simd::V p[3], simd::V uv[2], simd::V pu[3], simd::V pv[3]) {
  using simd::select;
  using simd::splat;
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const simd::V d[3] = {p[0] - m.origin.x, p[1] - m.origin.y, p[2] - m.origin.z};
  const simd::V ca = dot(d, m.a), cb = dot(d, m.b);
  if (m.kind == Mapping::Kind::kPlanar) {
    uv[0] = ca / m.scale.x + m.offset.x;
    uv[1] = cb / m.scale.y + m.offset.y;
    if constexpr (kFrame) {
      for (int c = 0; c < 3; ++c) pu[c] = splat(m.a[c] * m.scale.x), pv[c] = splat(m.b[c] * m.scale.y);
    }
    return;
  }
  const simd::V cz = dot(d, m.axis);
  const simd::V phi = simd::atan2(cb, ca);
  uv[0] = phi / kTwoPi * m.repeat.x + m.offset.x;
  const simd::V rxy = kFrame ? simd::vsqrt(ca * ca + cb * cb) : simd::V{};
  if (m.kind == Mapping::Kind::kCylindrical) {
    uv[1] = cz / m.scale.y + m.offset.y;
    if constexpr (kFrame) {
      const simd::M regular = rxy > 0.0;
      for (int c = 0; c < 3; ++c) {
        pu[c] = select(regular, (kTwoPi / m.repeat.x) * (-cb * m.a[c] + ca * m.b[c]), splat(0.0));
        pv[c] = splat(m.axis[c] * m.scale.y);
      }
    }
    return;
  }
  // Spherical: θ from the pole; the centre itself maps to the offset.
  const simd::V r = simd::vsqrt(simd::dot(d, d));
  const simd::M off_centre = r > 0.0;
  const simd::V theta = simd::acos(simd::vmax(simd::vmin(cz / r, splat(1.0)), splat(-1.0)));
  uv[0] = select(off_centre, uv[0], splat(m.offset.x));
  uv[1] = select(off_centre, theta / std::numbers::pi * m.repeat.y + m.offset.y, splat(m.offset.y));
  if constexpr (kFrame) {
    const simd::M regular = off_centre & (rxy > 1e-12 * r);  // at a pole the longitude has no derivative
    const simd::V cos_phi = ca / rxy, sin_phi = cb / rxy;
    const simd::V cos_t = cz / r, sin_t = rxy / r;
    const simd::V su = ((kTwoPi / m.repeat.x) * r) * sin_t, sv = (std::numbers::pi / m.repeat.y) * r;
    for (int c = 0; c < 3; ++c) {
      pu[c] = select(regular, su * (-sin_phi * m.a[c] + cos_phi * m.b[c]), splat(0.0));
      pv[c] = select(regular, sv * ((cos_t * cos_phi * m.a[c] + cos_t * sin_phi * m.b[c]) - sin_t * m.axis[c]), splat(0.0));
    }
  }
}
}  // namespace texture_detail

// Texture coordinates uv[0] = u, uv[1] = v of kLanes points p (p[0] = x ...), and with
// map_uv_frame the world-space derivatives of the surface position with respect to u and
// v (zero where the mapping is singular: a pole, the axis). Any p is safe: non-finite
// positions give non-finite coordinates, which sample() wraps to 0.
PHOSPHOR_LANES_INLINE void map_uv(const MappingBasis& m, const simd::V p[3], simd::V uv[2]) {
  texture_detail::map<false>(m, p, uv, nullptr, nullptr);
}
PHOSPHOR_LANES_INLINE void map_uv_frame(const MappingBasis& m, const simd::V p[3], simd::V uv[2], simd::V pu[3], simd::V pv[3]) {
  texture_detail::map<true>(m, p, uv, pu, pv);
}

// Blinn (1978) at kLanes points: N' = N + (B_u·(N×P_v) − B_v·(N×P_u)) / |P_u×P_v|,
// renormalised, for the bump heights' derivatives (bu, bv); a lane keeps its n where the
// perturbation is zero or the frame or the result is singular.
PHOSPHOR_LANES_INLINE void bump_normal(simd::V n[3], const simd::V pu[3], const simd::V pv[3], simd::V bu, simd::V bv) {
  using simd::cross;
  using simd::dot;
  simd::V c[3], n_pv[3], n_pu[3], np[3];
  cross(pu, pv, c);
  const simd::V area = simd::vsqrt(dot(c, c));
  cross(n, pv, n_pv);
  cross(n, pu, n_pu);
  for (int k = 0; k < 3; ++k) np[k] = n[k] + (bu * n_pv[k] - bv * n_pu[k]) / area;
  const simd::V len2 = dot(np, np);
  const simd::V len = simd::vsqrt(len2);
  const simd::M perturbed = ~((bu == 0.0) & (bv == 0.0)) & (area > 0.0) & (area < __builtin_inf()) & (len2 > 1e-24) &
                            (len2 < __builtin_inf());
  for (int k = 0; k < 3; ++k) n[k] = simd::select(perturbed, np[k] / len, n[k]);
}

namespace texture_detail {
// Bilinear lookup between the texels axis_texels() chose along x and y.
PHOSPHOR_LANES_INLINE void lookup(const Texture& t, const Axis& x, const Axis& y, int first, int count, simd::V* out) {
  typedef float F __attribute__((vector_size(simd::kLanes * sizeof(float))));  // texels as stored, widened at once
  const size_t ch = static_cast<size_t>(t.channels);
  const float* texels = t.texels.data();
  const float* row0[simd::kLanes];
  const float* row1[simd::kLanes];
  for (int i = 0; i < simd::kLanes; ++i) {
    row0[i] = texels + static_cast<size_t>(y.lo[i]) * t.width * ch + first;
    row1[i] = texels + static_cast<size_t>(y.hi[i]) * t.width * ch + first;
  }
  for (int k = 0; k < count; ++k) {
    F fa, fb, fc, fd;  // (x0, y0), (x1, y0), (x0, y1), (x1, y1)
    for (int i = 0; i < simd::kLanes; ++i) {
      const size_t x0 = static_cast<size_t>(x.lo[i]) * ch + k, x1 = static_cast<size_t>(x.hi[i]) * ch + k;
      fa[i] = row0[i][x0];
      fb[i] = row0[i][x1];
      fc[i] = row1[i][x0];
      fd[i] = row1[i][x1];
    }
    const simd::V a = __builtin_convertvector(fa, simd::V), b = __builtin_convertvector(fb, simd::V);
    const simd::V c = __builtin_convertvector(fc, simd::V), d = __builtin_convertvector(fd, simd::V);
    const simd::V top = a + x.weight * (b - a), bottom = c + x.weight * (d - c);
    out[k] = top + y.weight * (bottom - top);
  }
}
}  // namespace texture_detail

// Wrapped bilinear lookup at kLanes texture coordinates (u, v) (one repeat = [0, 1)) of
// channels [first, first + count): out[k] gets channel first + k. Written as nested
// a + f·(b − a) so a constant texture returns its value exactly. Any u, v is safe (NaN
// and infinities wrap to 0).
PHOSPHOR_LANES_INLINE void sample(const Texture& t, simd::V u, simd::V v, int first, int count, simd::V* out) {
  texture_detail::lookup(t, texture_detail::axis_texels(u, t.width), texture_detail::axis_texels(v, t.height), first, count, out);
}

// dB/du and dB/dv of channel 0 at kLanes points by central differences one texel apart
// (the four samples share their unshifted axes).
PHOSPHOR_LANES_INLINE void gradient(const Texture& t, simd::V u, simd::V v, simd::V out[2]) {
  using texture_detail::axis_texels;
  using texture_detail::lookup;
  const double du = 1.0 / t.width, dv = 1.0 / t.height;
  const texture_detail::Axis x = axis_texels(u, t.width), y = axis_texels(v, t.height);
  simd::V right, left, down, up;
  lookup(t, axis_texels(u + du, t.width), y, 0, 1, &right);
  lookup(t, axis_texels(u - du, t.width), y, 0, 1, &left);
  lookup(t, x, axis_texels(v + dv, t.height), 0, 1, &down);
  lookup(t, x, axis_texels(v - dv, t.height), 0, 1, &up);
  out[0] = (right - left) / (2 * du);
  out[1] = (down - up) / (2 * dv);
}

}  // namespace phosphor::shade

#pragma GCC diagnostic pop
