#include "host/shade/lighting.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace phosphor::shade {

namespace {
struct LightGeometry {
  glm::dvec3 to_light;  // unit L
  double attenuation;   // I_p/(d+d0)
  double n_dot_l;
};

LightGeometry light_geometry(const PointLight& light, const SurfacePoint& p) {
  const glm::dvec3 delta = light.position - p.position;
  const double d = glm::length(delta);
  LightGeometry g;
  g.to_light = d > 0.0 ? delta / d : p.normal;
  g.attenuation = light.intensity / (d + light.d0);
  g.n_dot_l = glm::dot(p.normal, g.to_light);
  return g;
}
}  // namespace

double ambient_term(const Material& m, double ambient) { return m.kd * ambient; }

double diffuse_term(const Material& m, const PointLight& light, const SurfacePoint& p) {
  const LightGeometry g = light_geometry(light, p);
  return g.n_dot_l > 0.0 ? m.kd * g.attenuation * g.n_dot_l : 0.0;
}

double specular_term(const Material& m, const PointLight& light, const SurfacePoint& p,
                     const glm::dvec3& eye) {
  if (m.specular == 0.0) return 0.0;
  const LightGeometry g = light_geometry(light, p);
  if (g.n_dot_l <= 0.0) return 0.0;
  const glm::dvec3 reflected = 2.0 * g.n_dot_l * p.normal - g.to_light;
  const glm::dvec3 to_eye = eye - p.position;
  const double eye_distance = glm::length(to_eye);
  if (eye_distance == 0.0) return 0.0;
  const double cos_phi = glm::dot(reflected, to_eye / eye_distance);
  if (cos_phi <= 0.0) return 0.0;
  return g.attenuation * m.specular * std::pow(cos_phi, m.exponent);
}

double intensity(const Material& m, std::span<const PointLight> lights, double ambient,
                 const SurfacePoint& p, const glm::dvec3& eye) {
  double total = ambient_term(m, ambient);
  for (const PointLight& light : lights) {
    total += diffuse_term(m, light, p) + specular_term(m, light, p, eye);
  }
  return total;
}

}  // namespace phosphor::shade
