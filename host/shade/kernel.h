// The shading kernel: the model at visible surface points, kLanes points of one material
// at a time. Per point (scalar, compiled per feature set F): position, normal, k_d with its
// pattern, reflectivity, bump. Per batch (double lanes, simd_math.h, one routine per
// instruction set chosen at run time): every light sample's incidence, diffuse term,
// w(θ), cosⁿφ, and the shadow tests. Every stage F leaves out is absent from the machine
// code; every stage F keeps runs with identity data (white pattern, flat bump, visibility
// 1) where a material or light does not use it, so the forced all-features path gives
// bit-identical results.
#pragma once

#include <cstdint>
#include <glm/geometric.hpp>
#include <utility>
#include <vector>

#include "host/shade/features.h"
#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/shadow_map.h"
#include "host/shade/shadow_pattern.h"
#include "host/shade/shadow_polyhedra.h"
#include "host/shade/simd_math.h"
#include "host/shade/texture.h"

namespace phosphor::shade {

struct PreparedMaterial {
  Rgb kd{0.0};
  SpecularCurve curve;
  double exponent = 1.0;
  bool has_specular = false;
  const Texture* pattern = nullptr;
  MappingBasis pattern_map;
  const Texture* reflectivity = nullptr;
  MappingBasis reflectivity_map;
  const Texture* bump = nullptr;
  MappingBasis bump_map;
  double bump_height = 0.0;
  double r = 1.0;
  double refraction_shift = 0.0;
};

struct PreparedLight {
  const std::vector<LightSample>* samples = nullptr;
  const ShadowMap* map = nullptr;
  const ShadowPattern* pattern = nullptr;
  std::vector<const ShadowPolyhedra*> polyhedra;  // per sample; per-pixel test (polyhedra, or pattern fallback)
  bool per_sample_test = false;                   // shadow kind is polyhedra
};

struct Prepared {
  const Geometry* geometry = nullptr;
  std::vector<PreparedMaterial> materials;
  std::vector<PreparedLight> lights;
  Rgb ambient{0.0};
  glm::dvec3 eye{0.0};
};

// kLanes surface points of one material, lanes [0, count) in use.
struct SurfaceBatch {
  int count = 0;
  const PreparedMaterial* material = nullptr;
  simd::V px, py, pz;  // position
  simd::V nx, ny, nz;  // unit shading normal (interpolated, bumped), facing the eye
  simd::V vx, vy, vz;  // unit direction to the eye (specular kernels only)
  simd::V kd[3];       // k_d with its pattern (channel 0 only on the grey path)
  simd::V w_scale;     // reflectivity map (1 without one)
  simd::V face[3];     // unit geometric normal, facing the eye (shadow kernels only)
  // Texture coordinates of the material's pattern, reflectivity and bump maps, and the bump
  // map's surface derivatives: prepare_lane() maps each point, shade_batch() samples them
  // in lanes, then bumps the normals (with a bump map, v holds the unnormalised direction
  // to the eye until then: its fallback is the bumped normal).
  simd::V pattern_uv[2], reflectivity_uv[2], bump_uv[2];
  glm::dvec3 bump_pu[simd::kLanes], bump_pv[simd::kLanes];
  uint32_t triangle[simd::kLanes];
  uint32_t object[simd::kLanes];
};

inline glm::dvec3 safe_unit(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double l2 = glm::dot(v, v);
  if (!(l2 > 1e-300) || !(l2 < 1e300)) return fallback;
  return v * (1.0 / std::sqrt(l2));
}

inline uint32_t material_of(const Prepared& sc, uint32_t tri) {
  const Geometry& g = *sc.geometry;
  return static_cast<uint32_t>(g.objects[g.triangle_object[tri]].material);
}

// Lane `lane` of `b` (whose material is triangle tri's) for the visible point of tri at
// barycentrics (b1, b2), with the stages of F compiled in; shade_batch() completes the
// textured terms.
template <uint32_t F>
void prepare_lane(const Prepared& sc, uint32_t tri, float fb1, float fb2, SurfaceBatch& b, int lane) {
  constexpr bool kColourPath = (F & kColour) != 0;
  const Geometry& g = *sc.geometry;
  const uint32_t* idx = &g.indices[3 * static_cast<size_t>(tri)];
  const glm::dvec3& p0 = g.positions[idx[0]];
  const glm::dvec3& p1 = g.positions[idx[1]];
  const glm::dvec3& p2 = g.positions[idx[2]];
  const double b1 = fb1, b2 = fb2, b0 = 1.0 - b1 - b2;
  const glm::dvec3 p = p0 + b1 * (p1 - p0) + b2 * (p2 - p0);
  glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);  // unnormalised until shadows need it
  const glm::dvec3 interpolated = b0 * g.normals[idx[0]] + b1 * g.normals[idx[1]] + b2 * g.normals[idx[2]];
  const double n2 = glm::dot(interpolated, interpolated);
  glm::dvec3 n = (n2 > 1e-300 && n2 < 1e300) ? interpolated * (1.0 / std::sqrt(n2)) : safe_unit(face, {0, 0, 1});
  const glm::dvec3 to_eye = sc.eye - p;
  // Seen from behind, a surface shows its other side.
  if (glm::dot(face, to_eye) < 0) {
    face = -face;
    n = -n;
  }
  const PreparedMaterial& m = *b.material;
  if constexpr ((F & kTextures) != 0) {
    if (m.pattern) {
      const glm::dvec2 uv = map_uv(m.pattern_map, p);
      b.pattern_uv[0][lane] = uv.x;
      b.pattern_uv[1][lane] = uv.y;
    }
    if (m.reflectivity) {
      const glm::dvec2 uv = map_uv(m.reflectivity_map, p);
      b.reflectivity_uv[0][lane] = uv.x;
      b.reflectivity_uv[1][lane] = uv.y;
    }
  }
  bool bumped = false;
  if constexpr ((F & kBump) != 0) {
    if (m.bump) {
      const UvFrame frame = map_uv_frame(m.bump_map, p);
      b.bump_uv[0][lane] = frame.uv.x;
      b.bump_uv[1][lane] = frame.uv.y;
      b.bump_pu[lane] = frame.pu;
      b.bump_pv[lane] = frame.pv;
      bumped = true;
    }
  }
  b.px[lane] = p.x;
  b.py[lane] = p.y;
  b.pz[lane] = p.z;
  b.nx[lane] = n.x;
  b.ny[lane] = n.y;
  b.nz[lane] = n.z;
  if constexpr ((F & kSpecular) != 0) {
    const glm::dvec3 v = bumped ? to_eye : safe_unit(to_eye, n);
    b.vx[lane] = v.x;
    b.vy[lane] = v.y;
    b.vz[lane] = v.z;
  }
  for (int c = 0; c < (kColourPath ? 3 : 1); ++c) b.kd[c][lane] = m.kd[c];
  b.w_scale[lane] = 1.0;
  if constexpr ((F & kShadows) != 0) {
    const glm::dvec3 unit_face = safe_unit(face, n);
    for (int c = 0; c < 3; ++c) b.face[c][lane] = unit_face[c];
  }
  b.triangle[lane] = tri;
  b.object[lane] = g.triangle_object[tri];
}

// The model's intensity I at every lane of b: out[c][i] for channel c (c = 0 only unless
// F has kColour), after sampling b's textures (pattern, reflectivity, bump: b's normals
// are the bumped ones afterwards). Lanes past b.count are filled from lane 0 first (so
// they compute harmless values).
void shade_batch(const Prepared& sc, uint32_t features, SurfaceBatch& b, simd::V out[3]);

// Gathers visible points per material into batches of kLanes and shades every full batch
// (and the partial ones at finish()); emit(tag, out, lane, normal) receives each point's
// intensity (out[c][lane]) and shading normal under the tag it was added with.
template <uint32_t F, typename Emit>
class BatchShader {
 public:
  BatchShader(const Prepared& sc, Emit emit) : sc_(sc), emit_(std::move(emit)), pending_(sc.materials.size()) {
    for (size_t m = 0; m < pending_.size(); ++m) pending_[m].batch.material = &sc.materials[m];
  }
  void add(uint32_t tri, float b1, float b2, size_t tag) {
    Pending& p = pending_[material_of(sc_, tri)];
    const int lane = p.batch.count++;
    prepare_lane<F>(sc_, tri, b1, b2, p.batch, lane);
    p.tag[lane] = tag;
    if (p.batch.count == simd::kLanes) flush(p);
  }
  void finish() {
    for (Pending& p : pending_) {
      if (p.batch.count > 0) flush(p);
    }
  }

 private:
  struct Pending {
    SurfaceBatch batch;
    size_t tag[simd::kLanes];
  };
  void flush(Pending& p) {
    simd::V out[3];
    shade_batch(sc_, F, p.batch, out);
    const SurfaceBatch& b = p.batch;
    for (int i = 0; i < b.count; ++i) emit_(p.tag[i], out, i, glm::dvec3{b.nx[i], b.ny[i], b.nz[i]});
    p.batch.count = 0;
  }
  const Prepared& sc_;
  Emit emit_;
  std::vector<Pending> pending_;
};

template <uint32_t F, typename Emit>
BatchShader<F, Emit> batch_shader(const Prepared& sc, Emit emit) {
  return BatchShader<F, Emit>(sc, std::move(emit));
}

}  // namespace phosphor::shade
