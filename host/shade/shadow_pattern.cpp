#include "host/shade/shadow_pattern.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "host/shade/raster.h"
#include "host/shade/simd_math.h"

// The lane routines pass 32-byte vectors by value; they are always inlined.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

ShadowPattern::ShadowPattern(const Scene& scene, const Geometry& g,
                             const std::vector<const ShadowPolyhedra*>& polys, int size, int threads)
    : size_(size) {
  params_.resize(g.objects.size());
  patterns_.resize(g.objects.size());
  for (size_t o = 0; o < g.objects.size(); ++o) {
    const SceneObject& obj = g.objects[o];
    Param& p = params_[o];
    p.kind = obj.kind;
    if (obj.kind == SceneObject::Kind::kPlane) {
      const Plane& pl = scene.planes[obj.source];
      const glm::dvec3 n = glm::normalize(pl.normal);
      const glm::dvec3 helper = std::abs(n.y) < 0.9 ? glm::dvec3{0, 1, 0} : glm::dvec3{1, 0, 0};
      p.center = pl.center;
      p.u = glm::normalize(glm::cross(helper, n)) * pl.half_size;
      p.v = glm::cross(n, p.u);
    } else if (obj.kind == SceneObject::Kind::kSphere) {
      p.center = scene.spheres[obj.source].center;
      p.u = glm::dvec3{scene.spheres[obj.source].radius, 0, 0};
    } else if (obj.kind == SceneObject::Kind::kBox) {
      p.lo = scene.boxes[obj.source].min;
      p.hi = scene.boxes[obj.source].max;
    }
  }
  for (size_t o = 0; o < g.objects.size(); ++o) {
    if (g.objects[o].kind == SceneObject::Kind::kMesh) continue;
    const int faces = params_[o].kind == SceneObject::Kind::kBox ? 6 : 1;
    std::vector<float>& tex = patterns_[o];
    tex.assign(static_cast<size_t>(faces) * size * size, 1.0f);
    parallel_for(faces * size, threads, [&](int row) {
      const int face = row / size, j = row % size;
      // kLanes neighbouring texels at a time (they mostly share the polyhedra's bins).
      constexpr int kL = simd::kLanes;
      uint32_t none[kL];
      std::fill(none, none + kL, kNoTriangle);
      for (int i0 = 0; i0 < size; i0 += kL) {
        simd::V x[3] = {};
        simd::M texels{};
        for (int i = i0; i < std::min(size, i0 + kL); ++i) {
          const glm::dvec3 q = point_at(params_[o], face, (i + 0.5) / size, (j + 0.5) / size);
          for (int c = 0; c < 3; ++c) x[c][i - i0] = q[c];
          texels[i - i0] = -1;
        }
        int lit[kL] = {};
        for (const ShadowPolyhedra* poly : polys) {
          const simd::M shadowed = poly->shadowed(x, none, texels, static_cast<uint32_t>(o));
          for (int k = 0; k < kL; ++k) lit[k] += shadowed[k] ? 0 : 1;
        }
        for (int i = i0; i < std::min(size, i0 + kL); ++i) {
          tex[(static_cast<size_t>(face) * size + j) * size + i] = static_cast<float>(lit[i - i0]) / polys.size();
        }
      }
    });
  }
}

glm::dvec3 ShadowPattern::point_at(const Param& p, int face, double s, double t) const {
  switch (p.kind) {
    case SceneObject::Kind::kPlane:
      return p.center + (2 * s - 1) * p.u + (2 * t - 1) * p.v;
    case SceneObject::Kind::kSphere: {
      const double theta = std::numbers::pi * t, phi = 2 * std::numbers::pi * s;
      return p.center + p.u.x * glm::dvec3{std::sin(theta) * std::cos(phi), std::cos(theta),
                                           -std::sin(theta) * std::sin(phi)};
    }
    case SceneObject::Kind::kBox: {
      const int axis = face / 2, a = (axis + 1) % 3, b = (axis + 2) % 3;
      glm::dvec3 x;
      x[axis] = (face % 2) ? p.hi[axis] : p.lo[axis];
      x[a] = p.lo[a] + s * (p.hi[a] - p.lo[a]);
      x[b] = p.lo[b] + t * (p.hi[b] - p.lo[b]);
      return x;
    }
    default:
      return p.center;
  }
}

void ShadowPattern::coords_of(const Param& p, const glm::dvec3& x, int& face, double& s, double& t) const {
  face = 0;
  switch (p.kind) {
    case SceneObject::Kind::kPlane: {
      const glm::dvec3 d = x - p.center;
      s = 0.5 + 0.5 * glm::dot(d, p.u) / glm::dot(p.u, p.u);
      t = 0.5 + 0.5 * glm::dot(d, p.v) / glm::dot(p.v, p.v);
      return;
    }
    case SceneObject::Kind::kSphere: {
      const glm::dvec3 d = x - p.center;
      const double r = glm::length(d);
      t = r > 0 ? std::acos(std::clamp(d.y / r, -1.0, 1.0)) / std::numbers::pi : 0.0;
      double phi = std::atan2(-d.z, d.x);
      if (phi < 0) phi += 2 * std::numbers::pi;
      s = phi / (2 * std::numbers::pi);
      return;
    }
    case SceneObject::Kind::kBox: {
      double best = INFINITY;
      for (int f = 0; f < 6; ++f) {
        const int axis = f / 2;
        const double dist = std::abs(x[axis] - ((f % 2) ? p.hi[axis] : p.lo[axis]));
        if (dist < best) {
          best = dist;
          face = f;
        }
      }
      const int axis = face / 2, a = (axis + 1) % 3, b = (axis + 2) % 3;
      s = (x[a] - p.lo[a]) / std::max(p.hi[a] - p.lo[a], 1e-300);
      t = (x[b] - p.lo[b]) / std::max(p.hi[b] - p.lo[b], 1e-300);
      return;
    }
    default:
      s = t = 0;
  }
}

double ShadowPattern::visibility(uint32_t object, const glm::dvec3& x) const {
  const std::vector<float>& tex = patterns_[object];
  const Param& p = params_[object];
  int face;
  double s, t;
  coords_of(p, x, face, s, t);
  const bool wrap_s = p.kind == SceneObject::Kind::kSphere;
  const double fx = s * size_ - 0.5, fy = t * size_ - 0.5;
  const double x0f = std::floor(fx), y0f = std::floor(fy);
  const double ax = fx - x0f, ay = fy - y0f;
  auto at = [&](int i, int j) {
    i = wrap_s ? ((i % size_) + size_) % size_ : std::clamp(i, 0, size_ - 1);
    j = std::clamp(j, 0, size_ - 1);
    return static_cast<double>(tex[(static_cast<size_t>(face) * size_ + j) * size_ + i]);
  };
  if (!std::isfinite(x0f) || !std::isfinite(y0f)) return 1.0;
  const int i0 = static_cast<int>(std::clamp(x0f, -2.0, size_ + 1.0)), j0 = static_cast<int>(std::clamp(y0f, -2.0, size_ + 1.0));
  const double top = at(i0, j0) + ax * (at(i0 + 1, j0) - at(i0, j0));
  const double bottom = at(i0, j0 + 1) + ax * (at(i0 + 1, j0 + 1) - at(i0, j0 + 1));
  return top + ay * (bottom - top);
}

size_t ShadowPattern::texels() const {
  size_t n = 0;
  for (const auto& p : patterns_) n += p.size();
  return n;
}

}  // namespace phosphor::shade
