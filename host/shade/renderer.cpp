#include "host/shade/renderer.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "driver/error.h"
#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"

namespace phosphor::shade {

namespace {
[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kInvalidInput, "scene " + path + ": " + what);
}
void finite(const std::string& path, double v) {
  if (!std::isfinite(v)) bad(path, "must be a finite number");
}
void finite(const std::string& path, const glm::dvec3& v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
    bad(path, "every component must be a finite number");
  }
}
void non_negative(const std::string& path, double v) {
  finite(path, v);
  if (v < 0) bad(path, "must be >= 0");
}
}  // namespace

void validate(const Scene& s) {
  const Camera& c = s.camera;
  finite("$.camera.eye", c.eye);
  finite("$.camera.target", c.target);
  finite("$.camera.up", c.up);
  if (glm::length(c.target - c.eye) == 0.0) bad("$.camera.target", "must differ from the eye");
  if (glm::length(glm::cross(c.target - c.eye, c.up)) == 0.0) {
    bad("$.camera.up", "must not be parallel to the viewing direction");
  }
  finite("$.camera.fov_y_degrees", c.fov_y_degrees);
  if (c.fov_y_degrees <= 0 || c.fov_y_degrees >= 180) bad("$.camera.fov_y_degrees", "must be in (0, 180)");
  finite("$.camera.near", c.near_plane);
  finite("$.camera.far", c.far_plane);
  if (!(c.near_plane > 0 && c.far_plane > c.near_plane)) {
    bad("$.camera", "needs 0 < near < far");
  }
  non_negative("$.ambient", s.ambient);
  if (s.materials.empty()) bad("$.materials", "needs at least one material");
  for (size_t i = 0; i < s.materials.size(); ++i) {
    const std::string p = "$.materials[" + std::to_string(i) + "]";
    non_negative(p + ".kd", s.materials[i].kd);
    non_negative(p + ".specular", s.materials[i].specular);
    non_negative(p + ".exponent", s.materials[i].exponent);
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const std::string p = "$.lights[" + std::to_string(i) + "]";
    finite(p + ".position", s.lights[i].position);
    non_negative(p + ".intensity", s.lights[i].intensity);
    non_negative(p + ".d0", s.lights[i].d0);
  }
  auto material_ok = [&](const std::string& p, int m) {
    if (m < 0 || m >= static_cast<int>(s.materials.size())) {
      bad(p + ".material", "index " + std::to_string(m) + " names no material (there are " +
                               std::to_string(s.materials.size()) + ")");
    }
  };
  for (size_t i = 0; i < s.spheres.size(); ++i) {
    const std::string p = "$.spheres[" + std::to_string(i) + "]";
    finite(p + ".center", s.spheres[i].center);
    finite(p + ".radius", s.spheres[i].radius);
    if (s.spheres[i].radius <= 0) bad(p + ".radius", "must be > 0");
    material_ok(p, s.spheres[i].material);
  }
  for (size_t i = 0; i < s.planes.size(); ++i) {
    const std::string p = "$.planes[" + std::to_string(i) + "]";
    finite(p + ".center", s.planes[i].center);
    finite(p + ".normal", s.planes[i].normal);
    if (glm::length(s.planes[i].normal) == 0.0) bad(p + ".normal", "must not be the zero vector");
    finite(p + ".half_size", s.planes[i].half_size);
    if (s.planes[i].half_size <= 0) bad(p + ".half_size", "must be > 0");
    material_ok(p, s.planes[i].material);
  }
}

Frame<float> render(const Scene& scene, int width, int height) {
  validate(scene);
  Frame<float> frame(width, height, 1, 0.0f);
  GBuffer g(width, height);
  rasterize(scene_meshes(scene, height), view_projection(scene.camera, width, height), g);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = g.index(x, y);
      if (g.material[i] < 0) continue;  // background: no light reaches the eye
      SurfacePoint p{g.position[i], g.normal[i]};
      const double len = glm::length(p.normal);
      p.normal = len > 0 ? p.normal / len : glm::dvec3(0, 1, 0);
      // Seen from behind, a surface shows its other side.
      if (glm::dot(p.normal, scene.camera.eye - p.position) < 0) p.normal = -p.normal;
      const double v = intensity(scene.materials[g.material[i]], scene.lights, scene.ambient, p,
                                 scene.camera.eye);
      frame.at(x, y) = static_cast<float>(v);
    }
  }
  return frame;
}

}  // namespace phosphor::shade
