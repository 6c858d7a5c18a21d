// The seed's reflection model at one surface point, in linear intensity: the terms
// (ambient, diffuse, specular), attenuation, w(θ), the numerically stable cosⁿφ, and the
// sample points that stand for a distributed source.
#pragma once

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "host/shade/scene.h"
#include "host/shade/simd_math.h"

namespace phosphor::shade {

struct SurfacePoint {
  glm::dvec3 position;
  glm::dvec3 normal;  // unit length, facing the viewer side the rasterizer chose
};

// One point (or direction) that light arrives from. A point source is one sample; a
// distributed source is `samples` of them sharing I_p; a directional source has
// `directional` set and `position` holding the unit direction *towards* the light.
struct LightSample {
  glm::dvec3 position;
  bool directional = false;
  Rgb intensity{0.0};
  double d0 = 0.0;
};

// The sample points of a light: stratified (jittered grid with a fixed hash, so frames
// repeat exactly) or Hammersley low-discrepancy points, over the rectangle, disc or sphere.
std::vector<LightSample> light_samples(const Light& light);

// 1/(d + d0), finite for every d ≥ 0, d0 ≥ 0 (the denominator is kept ≥ 1e-300).
inline double attenuation(double d, double d0) {
  const double den = d + d0;
  return 1.0 / (den > 1e-300 ? den : 1e-300);
}

// cosⁿφ for unit vectors R and V, relative error below 1e-12 for every n in [0, 1e6]
// (measured worst 2.6e-13: log(1 − x) and exp are good to ~4e-16, and n·log(1 − x) is at
// most 745 in magnitude where the result is a double): 1 − cos φ = |R − V|²/2 has no
// cancellation, and cosⁿφ = exp(n·log(1 − (1 − cos φ))).
// Zero when cos φ ≤ 0; exactly 1 for n = 0 (the naive pow(0, 0) path is avoided). The
// same lane code (simd_math.h) as the shading kernel.
double cos_power(const glm::dvec3& r, const glm::dvec3& v, double n);

// Direction to a light sample and its falloff f(d) at point p; `valid` is false when p
// sits exactly on the light (no direction exists, so the sample adds nothing).
struct Incidence {
  glm::dvec3 to_light{0.0};
  double falloff = 0.0;
  bool valid = false;
};
inline Incidence incidence(const LightSample& s, const glm::dvec3& p) {
  if (s.directional) return {s.position, 1.0, true};
  const glm::dvec3 delta = s.position - p;
  const double d2 = glm::dot(delta, delta);
  if (d2 > 1e-200) {
    const double d = std::sqrt(d2);
    return {delta / d, attenuation(d, s.d0), true};
  }
  // Tiny distances: scale first so d² does not underflow to 0.
  const double m = std::fmax(std::fabs(delta.x), std::fmax(std::fabs(delta.y), std::fabs(delta.z)));
  if (!(m > 0.0)) return {};
  const glm::dvec3 unit = delta / m;
  const double d = m * std::sqrt(glm::dot(unit, unit));
  return {delta / d, attenuation(d, s.d0), true};
}

// The cube face a direction (x, y, z) from a point source falls on: 0..5 for +x, −x, +y,
// −y, +z, −z (the shadow map's faces and the shadow polyhedra's bins).
inline int cube_face(double x, double y, double z) {
  const double ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  if (ax >= ay && ax >= az) return x >= 0 ? 0 : 1;
  if (ay >= az) return y >= 0 ? 2 : 3;
  return z >= 0 ? 4 : 5;
}

// w(θ) for cos θ = N·L in (0, 1]: a table is interpolated linearly in θ (degrees).
double specular_w(const SpecularCurve& curve, double cos_theta);
// The same for kLanes values of cos θ at once (the shading kernel's form).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
PHOSPHOR_LANES_INLINE simd::V specular_w(const SpecularCurve& w, simd::V cos_theta) {
  switch (w.kind) {
    case SpecularCurve::Kind::kConstant:
      return simd::splat(w.constant);
    case SpecularCurve::Kind::kFresnel:
      return w.scale * simd::fresnel_dielectric(cos_theta, w.ior);
    case SpecularCurve::Kind::kTable: {
      const simd::V theta = simd::acos_degrees(cos_theta);
      const auto& t = w.table;
      simd::V out = simd::splat(t.front().second);  // θ ≤ the first angle
      for (size_t i = 1; i < t.size(); ++i) {
        const double span = t[i].first - t[i - 1].first;
        if (!(span > 0)) continue;  // an empty segment is never the first one θ fits
        const simd::M in = (theta > t[i - 1].first) & (theta <= t[i].first);
        const simd::V f = (theta - t[i - 1].first) / span;
        // a + f·(b − a): exact when both ends are equal.
        out = simd::select(in, t[i - 1].second + f * (t[i].second - t[i - 1].second), out);
      }
      return simd::select(theta > t.back().first, simd::splat(t.back().second), out);
    }
  }
  return simd::splat(0.0);
}
#pragma GCC diagnostic pop
// The unpolarised Fresnel reflectance of a dielectric of index `ior` seen from air.
double fresnel_dielectric(double cos_theta, double ior);

// The individual terms for one light sample (used by tests and by the kernel through
// the same inline code).
// Ambient term k_d·I_a.
inline Rgb ambient_term(const Material& m, const Rgb& ambient) { return m.kd * ambient; }
// Diffuse term k_d·I_p·f(d)·max(N·L, 0).
Rgb diffuse_term(const Material& m, const LightSample& light, const SurfacePoint& p);
// Specular term I_p·f(d)·w(θ)·cosⁿφ, φ between the mirror direction R of L and the
// direction V to the eye; zero when N·L ≤ 0.
Rgb specular_term(const Material& m, const LightSample& light, const SurfacePoint& p,
                  const glm::dvec3& eye);
// The complete model without shadows or textures: ambient plus every light's terms.
Rgb intensity(const Material& m, const std::vector<LightSample>& lights, const Rgb& ambient,
              const SurfacePoint& p, const glm::dvec3& eye);

// Rec. 709 luminance of linear RGB; exactly the component for a grey value.
inline double luminance(const Rgb& c) {
  if (c.r == c.g && c.g == c.b) return c.r;
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

}  // namespace phosphor::shade
