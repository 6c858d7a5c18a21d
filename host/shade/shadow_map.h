// Shadows by hidden-surface removal from the light (Williams 1978): depth maps of the
// occluders seen from a point source (six cube faces) or along a directional source
// (one orthographic map fitted to the scene), looked up with 2×2 percentage-closer
// filtering. Acne is avoided by a depth bias that grows with the slope of the receiver
// (tan θ, clamped) plus an offset of the lookup point along the receiver's normal, both
// measured in shadow-map texels at the receiver's distance, so they scale with the scene.
#pragma once

#include <glm/mat4x4.hpp>
#include <vector>

#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"

namespace phosphor::shade {

class ShadowMap {
 public:
  ShadowMap(const Geometry& geometry, const std::vector<uint32_t>& occluders, const LightSample& light,
            int size, double bias_texels, int threads);
  // Fraction of the light reaching p (0 = shadowed), for a receiver with unit normal n.
  double visibility(const glm::dvec3& p, const glm::dvec3& n) const;

 private:
  struct Face {
    glm::dmat4 view_projection;
    VisibilityBuffer depth;
  };
  double distance_of_key(float key) const;
  double texel_world_size(double distance) const;

  LightSample light_;
  int size_ = 0;
  double bias_ = 1.5;
  double ortho_near_ = 0, ortho_far_ = 1, ortho_half_ = 1;
  glm::dvec3 ortho_axis_{0.0};  // unit direction the light travels
  glm::dvec3 ortho_origin_{0.0};
  std::vector<Face> faces_;  // 6 for a point, 1 for a directional source
};

}  // namespace phosphor::shade
