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

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "host/shade/lighting.h"
#include "host/shade/mesh.h"

namespace phosphor::shade {

class ShadowPolyhedra {
 public:
  ShadowPolyhedra(const Geometry& geometry, const std::vector<uint32_t>& occluders, const LightSample& light);
  // True when p is inside the shadow polyhedron of an occluder other than the receiver's
  // own triangle `receiver` (0xffffffff for none) and other than the triangles of object
  // `skip_object` (0xffffffff for none).
  bool shadowed(const glm::dvec3& p, uint32_t receiver, uint32_t skip_object = 0xffffffffu) const;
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
  bool inside(const Tri& t, const glm::dvec3& p) const;
  int cell_of(const glm::dvec3& p) const;

  LightSample light_;
  double tolerance_ = 0;  // plane-distance tolerance: keeps a surface from shadowing itself
  int grid_ = 0;          // cells per side (per face)
  glm::dvec3 a_{0.0}, b_{0.0};  // directional: axes across the beam
  glm::dvec2 lo_{0.0}, span_{1.0};
  std::vector<Tri> triangles_;
  std::vector<uint32_t> cell_start_;
  std::vector<uint32_t> cell_items_;
};

}  // namespace phosphor::shade
