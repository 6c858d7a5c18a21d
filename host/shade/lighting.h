// The seed's reflection model at one surface point, in linear intensity.
#pragma once

#include <glm/vec3.hpp>
#include <span>

#include "host/shade/scene.h"

namespace phosphor::shade {

struct SurfacePoint {
  glm::dvec3 position;
  glm::dvec3 normal;  // unit length, facing the viewer side the rasterizer chose
};

// Ambient term k_d·I_a.
double ambient_term(const Material& m, double ambient);
// Diffuse term of one point source: k_d·I_p/(d+d0)·max(N·L, 0).
double diffuse_term(const Material& m, const PointLight& light, const SurfacePoint& p);
// Specular term of one point source: I_p/(d+d0)·w·cosⁿφ, φ the angle between the
// mirror direction R of L and the direction V to the viewer; zero when N·L <= 0.
double specular_term(const Material& m, const PointLight& light, const SurfacePoint& p,
                     const glm::dvec3& eye);
// The complete model: ambient plus the diffuse and specular terms of every light.
double intensity(const Material& m, std::span<const PointLight> lights, double ambient,
                 const SurfacePoint& p, const glm::dvec3& eye);

}  // namespace phosphor::shade
