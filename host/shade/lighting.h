// The seed's reflection model at one surface point, in linear intensity: the terms
// (ambient, diffuse, specular), attenuation, w(θ), the numerically stable cosⁿφ, and the
// sample points that stand for a distributed source.
#pragma once

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "host/shade/scene.h"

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

// cosⁿφ for unit vectors R and V, relative error ~1e-13 for every n in [0, 1e6]:
// 1 − cos φ = |R − V|²/2 has no cancellation, and cosⁿφ = exp(n·log1p(−(1 − cos φ))).
// Zero when cos φ ≤ 0; exactly 1 for n = 0 (the naive pow(0, 0) path is avoided).
inline double cos_power(const glm::dvec3& r, const glm::dvec3& v, double n) {
  const glm::dvec3 diff = r - v;
  const double one_minus_cos = 0.5 * glm::dot(diff, diff);
  if (!(one_minus_cos < 1.0)) return 0.0;
  if (n == 0.0) return 1.0;
  // log1p(−x) ≤ −x, so n·x > 745 already means the result is below the smallest double.
  if (n * one_minus_cos > 745.0) return 0.0;
  const double e = n * std::log1p(-one_minus_cos);
  if (e < -745.0) return 0.0;  // below the smallest double: skip exp's work
  return std::exp(e);
}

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

// w(θ) for cos θ = N·L in (0, 1].
double specular_w(const SpecularCurve& curve, double cos_theta);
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
