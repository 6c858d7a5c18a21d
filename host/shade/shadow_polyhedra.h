// Exact hard shadows with shadow polyhedra (Crow 1977): every occluder triangle facing
// the light bounds, with the three planes through the light and its edges, the region of
// space it shadows. A point is in shadow exactly when it lies inside one of those
// polyhedra: behind the triangle's plane as seen from the light and inside its three side
// planes. No depth map, so no resolution limit and no bias. To test only the polyhedra
// that can contain a point, they are binned by the direction from the light: six cube
// faces of cells for a point source, one grid across the light's beam for a directional
// source; each triangle goes into every cell its (clipped) projection touches, so the
// binning is conservative and the test stays exact.
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/simd_math.h"

// The lane routine passes 32-byte vectors; it is always inlined into the kernel's clones.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

class ShadowPolyhedra {
 public:
  ShadowPolyhedra(const Geometry& geometry, const std::vector<uint32_t>& occluders, const LightSample& light);
  // True when p is inside the shadow polyhedron of an occluder other than the receiver's
  // own triangle `receiver` (0xffffffff for none) and other than the triangles of object
  // `skip_object` (0xffffffff for none).
  bool shadowed(const glm::dvec3& p, uint32_t receiver, uint32_t skip_object = 0xffffffffu) const;
  // The same for the lanes in `test` of kLanes points p with receivers receiver[i] (the
  // others are false). Neighbouring points mostly fall in one cell: then each polyhedron
  // of it is tested against all lanes at once.
  simd::M shadowed(const simd::V (&p)[3], const uint32_t (&receiver)[simd::kLanes], simd::M test,
                   uint32_t skip_object = 0xffffffffu) const;
  size_t polyhedra() const { return triangles_.size(); }

 private:
  struct Tri {
    glm::dvec3 v0, e1, e2;  // v0 and the edges to v1, v2
    glm::dvec3 n;           // unit normal, oriented so the light is on its positive side
    glm::dvec3 side[3];     // side-plane normals, oriented so the inside is positive
    double side_offset[3];  // inside: dot(side[k], p) ≥ side_offset[k]
    double plane_offset;    // dot(n, v0)
    uint32_t id;
    uint32_t object;
  };
  void precompute(Tri& t) const;
  int cell_of(const glm::dvec3& p) const;
  // (m, s, t): the direction d in cube face k's coordinates (m along the face axis).
  static glm::dvec3 face_coords(int k, const glm::dvec3& d) {
    const int ax = k / 2;
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    return {sign * d[ax], d[(ax + 1) % 3], d[(ax + 2) % 3]};
  }
  // The cell of g along an axis that holds x ∈ [−1, 1] (clamped; NaN gives 0).
  static int cell_index(double x, int g) {
    const double c = std::floor((x + 1.0) * 0.5 * g);
    return c >= g - 1 ? g - 1 : (c > 0 ? static_cast<int>(c) : 0);
  }

  LightSample light_;
  double tolerance_ = 0;  // plane-distance tolerance: keeps a surface from shadowing itself
  int grid_ = 0;          // cells per side (per face)
  glm::dvec3 a_{0.0}, b_{0.0};  // directional: axes across the beam
  glm::dvec2 lo_{0.0}, span_{1.0};
  std::vector<Tri> triangles_;
  std::vector<uint32_t> cell_start_;
  std::vector<uint32_t> cell_items_;
};

// Inline so that they are compiled into the shading kernel's per-instruction-set clones.
inline int ShadowPolyhedra::cell_of(const glm::dvec3& p) const {
  if (light_.directional) {
    const double x = (glm::dot(p, a_) - lo_.x) / span_.x * 2 - 1, y = (glm::dot(p, b_) - lo_.y) / span_.y * 2 - 1;
    return cell_index(y, grid_) * grid_ + cell_index(x, grid_);
  }
  const glm::dvec3 d = p - light_.position;
  const int k = cube_face(d.x, d.y, d.z);
  const glm::dvec3 f = face_coords(k, d);
  if (!(f.x > 0)) return -1;
  return k * grid_ * grid_ + cell_index(f.z / f.x, grid_) * grid_ + cell_index(f.y / f.x, grid_);
}

PHOSPHOR_LANES_INLINE simd::M ShadowPolyhedra::shadowed(const simd::V (&p)[3],
                                                       const uint32_t (&receiver)[simd::kLanes], simd::M test,
                                                       uint32_t skip_object) const {
  constexpr int kL = simd::kLanes;
  simd::M cell{};
  for (int i = 0; i < kL; ++i) {
    if (test[i]) cell[i] = cell_of({p[0][i], p[1][i], p[2][i]});
  }
  test &= cell >= 0;  // outside every bin: nothing shadows it
  simd::M own;        // the receivers' ids, to leave each lane's own triangle out
  for (int i = 0; i < kL; ++i) own[i] = receiver[i];
  simd::M hit{};
  // One pass per distinct cell among the lanes (usually one), testing that cell's polyhedra
  // against all of its lanes at once.
  while (simd::any(test)) {
    int first = 0;
    while (!test[first]) ++first;
    const int c = static_cast<int>(cell[first]);
    const simd::M lanes = test & (cell == c);
    test &= ~lanes;
    simd::M open = lanes;  // lanes not yet found in shadow
    for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const Tri& t = triangles_[cell_items_[k]];
      if (t.object == skip_object) continue;
      // inside() per lane: behind the triangle's plane (seen from the light) and inside its
      // three side planes, inclusive; the same dot products in the same order.
      simd::M in = open & (own != static_cast<int64_t>(t.id));
      in &= ((t.n.x * p[0] + t.n.y * p[1]) + t.n.z * p[2]) - t.plane_offset < -tolerance_;
      if (!simd::any(in)) continue;
      for (int e = 0; e < 3; ++e) {
        in &= ~(((t.side[e].x * p[0] + t.side[e].y * p[1]) + t.side[e].z * p[2]) < t.side_offset[e]);
      }
      open &= ~in;
      if (!simd::any(open)) break;
    }
    hit |= lanes & ~open;
  }
  return hit;
}

}  // namespace phosphor::shade

#pragma GCC diagnostic pop
