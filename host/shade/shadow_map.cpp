#include "host/shade/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace phosphor::shade {

namespace {
// Cube face k looks along kCubeAxis[k]; kUp[k] is its up vector.
const glm::dvec3 kUp[6] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
}  // namespace

ShadowMap::ShadowMap(const Geometry& g, const std::vector<uint32_t>& occluders, const LightSample& light,
                     int size, double bias_texels, int threads)
    : light_(light), size_(size), bias_(bias_texels) {
  const double extent = g.extent();
  RasterJob job;
  job.geometry = &g;
  job.triangles = &occluders;
  job.threads = threads;
  job.cull_back_faces = false;  // both sides occlude
  if (light.directional) {
    ortho_axis_ = -light.position;
    const glm::dvec3 center = 0.5 * (g.bounds_min + g.bounds_max);
    ortho_half_ = 0.5 * extent * 1.01;
    ortho_near_ = 0.0;
    ortho_far_ = 4.0 * ortho_half_;
    ortho_origin_ = center - ortho_axis_ * (2.0 * ortho_half_);
    const glm::dvec3 up = std::abs(ortho_axis_.y) < 0.9 ? glm::dvec3{0, 1, 0} : glm::dvec3{1, 0, 0};
    Face f;
    f.view_projection = glm::ortho(-ortho_half_, ortho_half_, -ortho_half_, ortho_half_, ortho_near_, ortho_far_) *
                        glm::lookAt(ortho_origin_, ortho_origin_ + ortho_axis_, up);
    f.depth.reset(size, size, true);
    job.view_projection = f.view_projection;
    job.projection = Projection::kOrthographic;
    rasterize(job, f.depth);
    faces_.push_back(std::move(f));
    return;
  }
  // The near plane sits far inside the scene's scale so nothing near the light is lost.
  const double far_dist = 4.0 * (extent + glm::length(light.position - g.bounds_min));
  const double near_dist = far_dist * 1e-7;
  job.projection = Projection::kPerspective;
  for (int k = 0; k < 6; ++k) {
    Face f;
    f.view_projection = glm::perspective(glm::radians(90.0), 1.0, near_dist, far_dist) *
                        glm::lookAt(light.position, light.position + glm::dvec3{kCubeAxis[k][0], kCubeAxis[k][1], kCubeAxis[k][2]}, kUp[k]);
    f.depth.reset(size, size, true);
    job.view_projection = f.view_projection;
    rasterize(job, f.depth);
    faces_.push_back(std::move(f));
  }
}

}  // namespace phosphor::shade
