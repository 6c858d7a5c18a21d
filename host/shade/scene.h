// Scene description: camera, objects, materials and lights of the seed's
// light-intensity model. Plain data; scene_json.h reads it, renderer.h draws it.
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace phosphor::shade {

struct Camera {
  glm::dvec3 eye{0.0, 1.0, 5.0};
  glm::dvec3 target{0.0, 0.5, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_degrees = 45.0;
  double near_plane = 0.1;
  double far_plane = 100.0;
};

// Reflection coefficients of the seed's complete model:
//   I = k_d·I_a + Σ I_p/(d+d0)·[k_d·(N·L) + w(θ)·cosⁿφ]
struct Material {
  std::string name = "default";
  double kd = 0.7;        // diffuse reflectivity k_d (also scales the ambient term)
  double specular = 0.0;  // w(θ), taken constant here
  double exponent = 1.0;  // n, the specular exponent
};

struct PointLight {
  glm::dvec3 position{2.0, 4.0, 3.0};
  double intensity = 1.0;  // I_p
  double d0 = 1.0;         // d0, keeps I_p/(d+d0) finite as d → 0
};

struct Sphere {
  glm::dvec3 center{0.0, 1.0, 0.0};
  double radius = 1.0;
  int material = 0;
};

// A finite square patch of a plane: centre, unit normal, half the side length.
struct Plane {
  glm::dvec3 center{0.0, 0.0, 0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};
  double half_size = 10.0;
  int material = 0;
};

struct Scene {
  Camera camera;
  double ambient = 0.1;  // I_a
  std::vector<Material> materials{Material{}};
  std::vector<PointLight> lights;
  std::vector<Sphere> spheres;
  std::vector<Plane> planes;
};

// The built-in scene of `phosphor demo`: a shiny sphere resting on a matte plane
// under one point light.
Scene default_scene();

}  // namespace phosphor::shade
