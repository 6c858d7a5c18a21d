#include "host/shade/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace phosphor::shade {

namespace {
// Cube face k looks along kAxis[k]; kUp[k] is its up vector.
const glm::dvec3 kAxis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const glm::dvec3 kUp[6] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};

int cube_face(const glm::dvec3& d) {
  const glm::dvec3 a = glm::abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0 ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0 ? 2 : 3;
  return d.z >= 0 ? 4 : 5;
}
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
                        glm::lookAt(light.position, light.position + kAxis[k], kUp[k]);
    f.depth.reset(size, size, true);
    job.view_projection = f.view_projection;
    rasterize(job, f.depth);
    faces_.push_back(std::move(f));
  }
}

double ShadowMap::distance_of_key(float key) const {
  if (light_.directional) return ortho_near_ + (1.0 - key) * (ortho_far_ - ortho_near_);
  return key > 0 ? 1.0 / key : INFINITY;
}

double ShadowMap::texel_world_size(double distance) const {
  if (light_.directional) return 2.0 * ortho_half_ / size_;
  return 2.0 * distance / size_;  // a 90° face is 2·d wide at distance d
}

double ShadowMap::visibility(const glm::dvec3& p, const glm::dvec3& normal) const {
  glm::dvec3 to_light;
  double dist;
  if (light_.directional) {
    to_light = light_.position;
    dist = glm::dot(p - ortho_origin_, ortho_axis_);
  } else {
    const glm::dvec3 d = light_.position - p;
    dist = glm::length(d);
    if (!(dist > 0)) return 1.0;
    to_light = d / dist;
  }
  // Receivers facing away from the light get no light anyway; use the normal on the lit side.
  const glm::dvec3 n = glm::dot(normal, to_light) >= 0 ? normal : -normal;
  const double cos_t = std::clamp(glm::dot(n, to_light), 0.0, 1.0);
  const double texel = texel_world_size(dist);
  // Normal offset grows toward grazing light (where acne is worst); depth bias with the slope.
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  const glm::dvec3 q = p + n * (bias_ * texel * (0.5 + sin_t));
  const double tan_t = cos_t > 0.2 ? sin_t / cos_t : 5.0;
  const double depth_bias = bias_ * texel * (0.5 + std::min(tan_t, 5.0));

  const Face* face;
  double q_dist;
  if (light_.directional) {
    face = &faces_[0];
    q_dist = glm::dot(q - ortho_origin_, ortho_axis_);
  } else {
    const glm::dvec3 d = q - light_.position;
    const int k = cube_face(d);
    face = &faces_[k];
    // Stored keys are 1/w, w the distance along the face axis; compare in that measure.
    q_dist = std::abs(glm::dot(d, kAxis[k]));
  }
  // Clip x, y and w of q, summed as glm's matrix product does (z is not needed: the
  // depth compare uses distances).
  const glm::dmat4& m = face->view_projection;
  auto clip = [&](int r) { return (m[0][r] * q.x + m[1][r] * q.y) + (m[2][r] * q.z + m[3][r]); };
  const double cx = clip(0), cy = clip(1), cw = clip(3);
  if (!(cw > 0)) return 1.0;
  const double u = (cx / cw * 0.5 + 0.5) * size_ - 0.5;
  const double v = (0.5 - cy / cw * 0.5) * size_ - 0.5;
  if (!std::isfinite(u) || !std::isfinite(v)) return 1.0;
  const double fu = std::floor(u), fv = std::floor(v);
  const double tu = u - fu, tv = v - fv;
  auto lit = [&](int x, int y) {
    x = std::clamp(x, 0, size_ - 1);
    y = std::clamp(y, 0, size_ - 1);
    const float key = face->depth.depth[face->depth.index(x, y)];
    if (key <= 0.0f) return 1.0;  // nothing between the light and this direction
    return q_dist <= distance_of_key(key) + depth_bias ? 1.0 : 0.0;
  };
  const int x0 = static_cast<int>(fu), y0 = static_cast<int>(fv);
  const double l00 = lit(x0, y0), l10 = lit(x0 + 1, y0), l01 = lit(x0, y0 + 1), l11 = lit(x0 + 1, y0 + 1);
  const double top = l00 + tu * (l10 - l00);
  const double bottom = l01 + tu * (l11 - l01);
  return top + tv * (bottom - top);
}

}  // namespace phosphor::shade
