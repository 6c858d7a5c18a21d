// Shadows by hidden-surface removal from the light (Williams 1978): depth maps of the
// occluders seen from a point source (six cube faces) or along a directional source
// (one orthographic map fitted to the scene), looked up with 2×2 percentage-closer
// filtering. Acne is avoided by a depth bias that grows with the slope of the receiver
// (tan θ, clamped) plus an offset of the lookup point along the receiver's normal, both
// measured in shadow-map texels at the receiver's distance, so they scale with the scene.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"
#include "host/shade/simd_math.h"

// The lane routine passes 32-byte vectors; it is always inlined into the kernel's clones.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

// Cube face k of a point source's map looks along kCubeAxis[k].
inline constexpr double kCubeAxis[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

class ShadowMap {
 public:
  ShadowMap(const Geometry& geometry, const std::vector<uint32_t>& occluders, const LightSample& light,
            int size, double bias_texels, int threads);
  // Fraction of the light reaching each lane's point p (0 = shadowed), for receivers with
  // unit normals n; lanes outside `want` get 1 without a lookup. One lane's result depends
  // only on that lane's inputs (per-lane IEEE arithmetic), so the lanes agree with a
  // one-point call.
  simd::V visibility(const simd::V (&p)[3], const simd::V (&n)[3], simd::M want) const;

  // The maps as built, read by the llvmpipe peer (bench/shade/llvmpipe_peer.cpp) so it tests
  // against the same texels: faces +x, −x, +y, −y, +z, −z for a point source, one for a
  // directional one; size()² nearness keys per face, rows from the top (VisibilityBuffer).
  size_t face_count() const { return faces_.size(); }
  const glm::dmat4& face_view_projection(size_t k) const { return faces_[k].view_projection; }
  const std::vector<float>& face_keys(size_t k) const { return faces_[k].depth.depth; }
  int size() const { return size_; }

 private:
  struct Face {
    glm::dmat4 view_projection;
    VisibilityBuffer depth;
  };

  LightSample light_;
  int size_ = 0;
  double bias_ = 1.5;
  double ortho_near_ = 0, ortho_far_ = 1, ortho_half_ = 1;
  glm::dvec3 ortho_axis_{0.0};  // unit direction the light travels
  glm::dvec3 ortho_origin_{0.0};
  std::vector<Face> faces_;  // 6 for a point, 1 for a directional source
};

// Inline so that it is compiled into the shading kernel's per-instruction-set clones.
PHOSPHOR_LANES_INLINE simd::V ShadowMap::visibility(const simd::V (&p)[3], const simd::V (&normal)[3],
                                                    simd::M want) const {
  using simd::M;
  using simd::select;
  using simd::splat;
  using simd::V;
  constexpr int kL = simd::kLanes;
  M ok = want;
  V to_light[3], dist;
  if (light_.directional) {
    for (int c = 0; c < 3; ++c) to_light[c] = splat(light_.position[c]);
    dist = ((p[0] - ortho_origin_.x) * ortho_axis_.x + (p[1] - ortho_origin_.y) * ortho_axis_.y) +
           (p[2] - ortho_origin_.z) * ortho_axis_.z;
  } else {
    V d[3];
    for (int c = 0; c < 3; ++c) d[c] = light_.position[c] - p[c];
    dist = simd::vsqrt((d[0] * d[0] + d[1] * d[1]) + d[2] * d[2]);
    ok &= dist > 0.0;
    for (int c = 0; c < 3; ++c) to_light[c] = d[c] / dist;
  }
  // Receivers facing away from the light get no light anyway; use the normal on the lit side.
  const M away = ~((normal[0] * to_light[0] + normal[1] * to_light[1]) + normal[2] * to_light[2] >= 0.0);
  V n[3];
  for (int c = 0; c < 3; ++c) n[c] = select(away, -normal[c], normal[c]);
  V cos_t = (n[0] * to_light[0] + n[1] * to_light[1]) + n[2] * to_light[2];
  cos_t = select(cos_t < 0.0, splat(0.0), select(1.0 < cos_t, splat(1.0), cos_t));
  // Texel size at the receiver's distance (a 90° face is 2·d wide at distance d).
  const V texel = light_.directional ? splat(2.0 * ortho_half_ / size_) : (2.0 * dist) / static_cast<double>(size_);
  // Normal offset grows toward grazing light (where acne is worst); depth bias with the slope.
  const V one_minus = 1.0 - cos_t * cos_t;
  const V sin_t = simd::vsqrt(select(0.0 < one_minus, one_minus, splat(0.0)));
  const V offset = (bias_ * texel) * (0.5 + sin_t);
  V q[3];
  for (int c = 0; c < 3; ++c) q[c] = p[c] + n[c] * offset;
  const V tan_t = select(cos_t > 0.2, sin_t / cos_t, splat(5.0));
  const V depth_bias = (bias_ * texel) * (0.5 + select(5.0 < tan_t, splat(5.0), tan_t));

  // The face each lane looks up, and its distance in that face's measure (stored keys are
  // 1/w, w the distance along the face axis); clip x, y and w of q summed as glm's matrix
  // product does (z is not needed: the depth compare uses distances).
  int face[kL];
  V q_dist;
  if (light_.directional) {
    for (int i = 0; i < kL; ++i) face[i] = 0;
    q_dist = ((q[0] - ortho_origin_.x) * ortho_axis_.x + (q[1] - ortho_origin_.y) * ortho_axis_.y) +
             (q[2] - ortho_origin_.z) * ortho_axis_.z;
  } else {
    // cube_face() in lanes; the distance along a face's axis is that component's magnitude.
    V d[3], a[3];
    for (int c = 0; c < 3; ++c) {
      d[c] = q[c] - light_.position[c];
      a[c] = simd::vabs(d[c]);
    }
    const M x_major = (a[0] >= a[1]) & (a[0] >= a[2]);
    const M y_major = ~x_major & (a[1] >= a[2]);
    q_dist = select(x_major, a[0], select(y_major, a[1], a[2]));
    const V f = select(x_major, select(d[0] >= 0.0, splat(0.0), splat(1.0)),
                       select(y_major, select(d[1] >= 0.0, splat(2.0), splat(3.0)),
                              select(d[2] >= 0.0, splat(4.0), splat(5.0))));
    for (int i = 0; i < kL; ++i) face[i] = static_cast<int>(f[i]);
  }
  bool one_face = true;
  for (int i = 1; i < kL; ++i) one_face = one_face && face[i] == face[0];
  V m[4][3];  // m[column][row r ∈ {x, y, w}] per lane
  constexpr int kRow[3] = {0, 1, 3};
  for (int col = 0; col < 4; ++col) {
    for (int r = 0; r < 3; ++r) {
      if (one_face) {
        m[col][r] = splat(faces_[face[0]].view_projection[col][kRow[r]]);
      } else {
        for (int i = 0; i < kL; ++i) m[col][r][i] = faces_[face[i]].view_projection[col][kRow[r]];
      }
    }
  }
  V clip[3];
  for (int r = 0; r < 3; ++r) clip[r] = (m[0][r] * q[0] + m[1][r] * q[1]) + (m[2][r] * q[2] + m[3][r]);
  ok &= clip[2] > 0.0;
  const double size = size_;
  const V u = (clip[0] / clip[2] * 0.5 + 0.5) * size - 0.5;
  const V v = (0.5 - clip[1] / clip[2] * 0.5) * size - 0.5;
  ok &= ((u - u) == 0.0) & ((v - v) == 0.0);  // finite
  if (!simd::any(ok)) return splat(1.0);
  const V fu = simd::vfloor(select(ok, u, splat(0.0))), fv = simd::vfloor(select(ok, v, splat(0.0)));
  const V tu = u - fu, tv = v - fv;
  // 2×2 percentage-closer filter: a texel lets the light through when nothing was drawn
  // there, or when the receiver is no farther than the stored occluder plus the bias.
  // Texel addresses in lanes (integers in doubles, exact): lookups clamp to the map. Lanes
  // outside `ok` read texel (0, 0) of their face; the result ignores them.
  const double last = size_ - 1;
  const V xa = simd::vmin(simd::vmax(fu, splat(0.0)), splat(last)), xb = simd::vmin(simd::vmax(fu + 1.0, splat(0.0)), splat(last));
  const V ya = simd::vmin(simd::vmax(fv, splat(0.0)), splat(last)), yb = simd::vmin(simd::vmax(fv + 1.0, splat(0.0)), splat(last));
  const V row_a = ya * size, row_b = yb * size;
  const V at[4] = {row_a + xa, row_a + xb, row_b + xa, row_b + xb};
  typedef int32_t Index __attribute__((vector_size(kL * 4)));  // texels < 8192² (kMaxShadowMapSize)
  const float* keys[kL];
  for (int i = 0; i < kL; ++i) keys[i] = faces_[face[i]].depth.depth.data();
  V key[4];
  for (int k = 0; k < 4; ++k) {
    const Index index = __builtin_convertvector(at[k], Index);
    for (int i = 0; i < kL; ++i) key[k][i] = keys[i][index[i]];
  }
  V lit[4];
  for (int k = 0; k < 4; ++k) {
    // The occluder's distance from its key.
    const V occluder = light_.directional ? ortho_near_ + (1.0 - key[k]) * (ortho_far_ - ortho_near_) : 1.0 / key[k];
    lit[k] = select((key[k] <= 0.0) | (q_dist <= occluder + depth_bias), splat(1.0), splat(0.0));
  }
  const V top = lit[0] + tu * (lit[1] - lit[0]);
  const V bottom = lit[2] + tu * (lit[3] - lit[2]);
  return select(ok, top + tv * (bottom - top), splat(1.0));
}

}  // namespace phosphor::shade

#pragma GCC diagnostic pop
