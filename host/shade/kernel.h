// The shading kernel: the model at visible surface points, kLanes points of one material
// at a time. Per point (scalar, compiled per feature set F): the triangle and the
// barycentrics. Per batch (double lanes, simd_math.h, one routine per instruction set
// chosen at run time): position, normal, texture mappings and lookups (k_d's pattern,
// reflectivity, bump), then every light sample's incidence, diffuse term, w(θ), cosⁿφ,
// and the shadow tests. Every stage F leaves out is absent from the machine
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

// kLanes surface points of one material, lanes [0, count) in use. prepare_lane() records
// each point (triangle and barycentrics); shade_batch() interpolates, maps and samples the
// textures and bumps the normals in lanes before the light loop, filling lanes past count
// from lane 0 (so they compute harmless values).
struct SurfaceBatch {
  int count = 0;
  const PreparedMaterial* material = nullptr;
  uint32_t triangle[simd::kLanes];
  uint32_t object[simd::kLanes];  // shadow kernels only
  simd::V b1, b2;                 // barycentrics of vertices 1 and 2
  // Set by shade_batch():
  simd::V px, py, pz;  // position
  simd::V nx, ny, nz;  // unit shading normal (interpolated, bumped), facing the eye
  simd::V vx, vy, vz;  // unit direction to the eye (specular kernels only)
  simd::V kd[3];       // k_d with its pattern (channel 0 only on the grey path)
  simd::V w_scale;     // reflectivity map (1 without one)
  simd::V face[3];     // unit geometric normal, facing the eye (shadow kernels only)
};

// simd::unit_or() for one vector (the kernel's peers use it).
inline glm::dvec3 safe_unit(const glm::dvec3& v, const glm::dvec3& fallback) {
  simd::V lanes[3], fallbacks[3];
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < simd::kLanes; ++i) lanes[c][i] = v[c], fallbacks[c][i] = fallback[c];  // not splat(): it turns −0 into +0
  }
  simd::unit_or(lanes, fallbacks);
  return {lanes[0][0], lanes[1][0], lanes[2][0]};
}

inline uint32_t material_of(const Prepared& sc, uint32_t tri) {
  const Geometry& g = *sc.geometry;
  return static_cast<uint32_t>(g.objects[g.triangle_object[tri]].material);
}

// Records the visible point of triangle tri (whose material is b's) at barycentrics
// (b1, b2) in lane `lane` of b, for the stages of F.
template <uint32_t F>
void prepare_lane(const Prepared& sc, uint32_t tri, float b1, float b2, SurfaceBatch& b, int lane) {
  b.triangle[lane] = tri;
  b.b1[lane] = b1;
  b.b2[lane] = b2;
  if constexpr ((F & kShadows) != 0) b.object[lane] = sc.geometry->triangle_object[tri];
}

// The model's intensity I at every lane of b: out[c][i] for channel c (c = 0 only unless
// F has kColour), after completing b's surface points (positions, normals bumped, k_d
// with its pattern: see SurfaceBatch).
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
