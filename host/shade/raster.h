// Z-buffer rasterization of triangle meshes into a G-buffer: for every pixel, the
// nearest surface's world position, normal and material. Shading reads it afterwards,
// so each visible pixel is shaded exactly once.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "host/shade/mesh.h"

namespace phosphor::shade {

struct GBuffer {
  int width = 0;
  int height = 0;
  std::vector<float> depth;  // NDC depth in [0,1]; 1 = background (far plane)
  std::vector<glm::dvec3> position;
  std::vector<glm::dvec3> normal;
  std::vector<int> material;  // -1 where no surface was drawn

  GBuffer(int w, int h);
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
};

glm::dmat4 view_projection(const Camera& camera, int width, int height);

// Draws every triangle with the top-left fill rule, perspective-correct interpolation and
// clipping at the near plane. Pixel (x, y) samples at (x+0.5, y+0.5); row 0 is the top.
void rasterize(const std::vector<Mesh>& meshes, const glm::dmat4& view_projection, GBuffer& gbuffer);

}  // namespace phosphor::shade
