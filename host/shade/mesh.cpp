#include "host/shade/mesh.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace phosphor::shade {

Mesh tessellate(const Sphere& sphere, int stacks, int slices) {
  Mesh mesh;
  mesh.material = sphere.material;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;  // from +y down
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      const glm::dvec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                         -std::sin(theta) * std::sin(phi)};
      mesh.normals.push_back(n);
      mesh.positions.push_back(sphere.center + sphere.radius * n);
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = i * row + j, b = a + row, c = b + 1, d = a + 1;
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {d, b, c});
    }
  }
  return mesh;
}

Mesh tessellate(const Plane& plane) {
  Mesh mesh;
  mesh.material = plane.material;
  const glm::dvec3 n = glm::normalize(plane.normal);
  // Any vector not parallel to n gives the patch's in-plane axes.
  const glm::dvec3 helper = std::abs(n.y) < 0.9 ? glm::dvec3{0, 1, 0} : glm::dvec3{1, 0, 0};
  const glm::dvec3 u = glm::normalize(glm::cross(helper, n)) * plane.half_size;
  const glm::dvec3 v = glm::cross(n, u);
  mesh.positions = {plane.center - u - v, plane.center + u - v, plane.center + u + v,
                    plane.center - u + v};
  mesh.normals.assign(4, n);
  // Winding chosen so the triangles face along n.
  mesh.indices = {0, 2, 1, 0, 3, 2};
  if (glm::dot(glm::cross(mesh.positions[2] - mesh.positions[0], mesh.positions[1] - mesh.positions[0]), n) < 0) {
    mesh.indices = {0, 1, 2, 0, 2, 3};
  }
  return mesh;
}

std::vector<Mesh> scene_meshes(const Scene& scene, int frame_height) {
  std::vector<Mesh> meshes;
  const int stacks = std::clamp(frame_height / 8, 16, 256);
  for (const Sphere& s : scene.spheres) meshes.push_back(tessellate(s, stacks, 2 * stacks));
  for (const Plane& p : scene.planes) meshes.push_back(tessellate(p));
  return meshes;
}

}  // namespace phosphor::shade
