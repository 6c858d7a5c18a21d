// Triangle meshes: every scene object becomes one before rasterization.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "host/shade/scene.h"

namespace phosphor::shade {

struct Mesh {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;  // one per position, unit length
  std::vector<uint32_t> indices;    // three per triangle, counter-clockwise seen from outside
  int material = 0;
};

Mesh tessellate(const Sphere& sphere, int stacks, int slices);
Mesh tessellate(const Plane& plane);
// Every object of the scene as a mesh (spheres at a tessellation fine enough for
// a frame of this height).
std::vector<Mesh> scene_meshes(const Scene& scene, int frame_height);

}  // namespace phosphor::shade
