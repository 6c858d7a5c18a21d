#include "host/shade/lighting.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

// The scalar entry points run the kernel's lane code on one lane (see kernel.cpp).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

namespace {

// A fixed integer hash (lowbias32): jitter that is the same on every run and machine.
double hash01(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return (x >> 8) * (1.0 / 16777216.0);
}

double radical_inverse2(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffU) << 8) | ((i & 0xff00ff00U) >> 8);
  i = ((i & 0x0f0f0f0fU) << 4) | ((i & 0xf0f0f0f0U) >> 4);
  i = ((i & 0x33333333U) << 2) | ((i & 0xccccccccU) >> 2);
  i = ((i & 0x55555555U) << 1) | ((i & 0xaaaaaaaaU) >> 1);
  return i * (1.0 / 4294967296.0);
}

// Unit-square sample points: a jittered gx×gy grid, or the first n Hammersley points.
std::vector<glm::dvec2> unit_square_points(int n, Sampling sampling) {
  std::vector<glm::dvec2> pts;
  if (sampling == Sampling::kHammersley) {
    for (int i = 0; i < n; ++i) pts.push_back({(i + 0.5) / n, radical_inverse2(static_cast<uint32_t>(i))});
    return pts;
  }
  const int gx = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))));
  const int gy = (n + gx - 1) / gx;
  for (int j = 0; j < gy; ++j) {
    for (int i = 0; i < gx; ++i) {
      const uint32_t k = static_cast<uint32_t>(j * gx + i);
      pts.push_back({(i + hash01(2 * k + 1)) / gx, (j + hash01(2 * k + 2)) / gy});
    }
  }
  return pts;
}

// Two unit vectors perpendicular to n and to each other.
void basis(const glm::dvec3& n, glm::dvec3& a, glm::dvec3& b) {
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0};
  a = glm::normalize(glm::cross(helper, n));
  b = glm::cross(n, a);
}

}  // namespace

std::vector<LightSample> light_samples(const Light& l) {
  using K = Light::Kind;
  if (l.kind == K::kPoint) return {LightSample{l.position, false, l.intensity, l.d0}};
  if (l.kind == K::kDirectional) {
    return {LightSample{-glm::normalize(l.direction), true, l.intensity, 0.0}};
  }
  const std::vector<glm::dvec2> pts = unit_square_points(std::max(1, l.samples), l.sampling);
  const Rgb share = l.intensity / static_cast<double>(pts.size());
  std::vector<LightSample> out;
  out.reserve(pts.size());
  for (const glm::dvec2& s : pts) {
    glm::dvec3 p;
    if (l.kind == K::kRectangle) {
      p = l.position + (s.x - 0.5) * l.edge_u + (s.y - 0.5) * l.edge_v;
    } else if (l.kind == K::kDisc) {
      // Shirley–Chiu concentric map keeps the strata compact on the disc.
      const double a = 2 * s.x - 1, b = 2 * s.y - 1;
      double r = 0, phi = 0;
      if (a == 0 && b == 0) {
      } else if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = std::numbers::pi / 4 * (b / a);
      } else {
        r = b;
        phi = std::numbers::pi / 2 - std::numbers::pi / 4 * (a / b);
      }
      glm::dvec3 u, v;
      basis(glm::normalize(l.direction), u, v);
      p = l.position + l.radius * r * (std::cos(phi) * u + std::sin(phi) * v);
    } else {  // sphere: uniform over its surface
      const double z = 1 - 2 * s.x;
      const double rxy = std::sqrt(std::max(0.0, 1 - z * z));
      const double phi = 2 * std::numbers::pi * s.y;
      p = l.position + l.radius * glm::dvec3{rxy * std::cos(phi), rxy * std::sin(phi), z};
    }
    out.push_back({p, false, share, l.d0});
  }
  return out;
}

double cos_power(const glm::dvec3& r, const glm::dvec3& v, double n) {
  const glm::dvec3 diff = r - v;
  return simd::cos_power(simd::splat(0.5 * glm::dot(diff, diff)), n)[0];
}

double fresnel_dielectric(double c, double ior) { return simd::fresnel_dielectric(simd::splat(c), ior)[0]; }

double specular_w(const SpecularCurve& w, double cos_theta) { return specular_w(w, simd::splat(cos_theta))[0]; }

Rgb diffuse_term(const Material& m, const LightSample& light, const SurfacePoint& p) {
  const Incidence in = incidence(light, p.position);
  const double n_dot_l = glm::dot(p.normal, in.to_light);
  if (!in.valid || !(n_dot_l > 0.0)) return Rgb{0.0};
  return m.kd * (light.intensity * (in.falloff * n_dot_l));
}

Rgb specular_term(const Material& m, const LightSample& light, const SurfacePoint& p,
                  const glm::dvec3& eye) {
  const Incidence in = incidence(light, p.position);
  const double n_dot_l = glm::dot(p.normal, in.to_light);
  if (!in.valid || !(n_dot_l > 0.0)) return Rgb{0.0};
  const glm::dvec3 to_eye = eye - p.position;
  const double e2 = glm::dot(to_eye, to_eye);
  if (!(e2 > 0.0)) return Rgb{0.0};
  const glm::dvec3 v = to_eye / std::sqrt(e2);
  const glm::dvec3 r = 2.0 * n_dot_l * p.normal - in.to_light;
  const double w = specular_w(m.specular, n_dot_l);
  return light.intensity * (in.falloff * w * cos_power(r, v, m.exponent));
}

Rgb intensity(const Material& m, const std::vector<LightSample>& lights, const Rgb& ambient,
              const SurfacePoint& p, const glm::dvec3& eye) {
  Rgb total = ambient_term(m, ambient);
  for (const LightSample& l : lights) total += diffuse_term(m, l, p) + specular_term(m, l, p, eye);
  return total;
}

Light point_light(glm::dvec3 position, double intensity, double d0) {
  Light l;
  l.kind = Light::Kind::kPoint;
  l.position = position;
  l.intensity = Rgb{intensity};
  l.d0 = d0;
  return l;
}

}  // namespace phosphor::shade
