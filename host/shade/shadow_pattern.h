// Shadow patterns: for each analytic receiver surface (plane patch, sphere, box) and each
// light, a texture over the surface's own parameterisation holding the fraction of the
// light's sample points that reach that spot (exact, by shadow polyhedra per sample, so a
// distributed source gives soft shadows). The pattern depends only on the lights and the
// geometry, not on the camera: computed once, it stays valid for every viewpoint and is
// reused by every later frame of the same Renderer until the lights or objects change.
#pragma once

#include <memory>
#include <vector>

#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/shadow_polyhedra.h"

namespace phosphor::shade {

class ShadowPattern {
 public:
  // Patterns for every analytic object of `scene` (meshes get none: see covers()), from
  // the shadow polyhedra of each of the light's samples. The receiver's own triangles are
  // skipped (these surfaces are convex and do not shadow themselves; N·L darkens their
  // far side).
  ShadowPattern(const Scene& scene, const Geometry& geometry,
                const std::vector<const ShadowPolyhedra*>& per_sample, int size, int threads);
  bool covers(uint32_t object) const { return object < patterns_.size() && !patterns_[object].empty(); }
  // The stored visibility at point p on object `object` (bilinear between texels).
  double visibility(uint32_t object, const glm::dvec3& p) const;
  size_t texels() const;

 private:
  struct Param {
    SceneObject::Kind kind;
    glm::dvec3 center{0.0}, u{0.0}, v{0.0};  // plane: centre and half-axes; sphere: centre, radius in u.x
    glm::dvec3 lo{0.0}, hi{0.0};             // box
  };
  glm::dvec3 point_at(const Param& p, int face, double s, double t) const;
  void coords_of(const Param& p, const glm::dvec3& x, int& face, double& s, double& t) const;

  int size_ = 0;
  std::vector<Param> params_;
  std::vector<std::vector<float>> patterns_;  // per object: faces·size² texels (empty: not covered)
};

}  // namespace phosphor::shade
