#include "host/shade/kernel.h"

// The lane functions take and return 32-byte vectors; they are always inlined into the
// cloned entry point, so the note GCC gives about their calling convention is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {

namespace {

using simd::M;
using simd::V;

// One routine per instruction set, picked once by the dynamic loader (GCC function
// multiversioning). Lane arithmetic is IEEE per element and FMA contraction is off, so
// every clone gives the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PHOSPHOR_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PHOSPHOR_KERNEL_CLONES
#endif

// Every lane's surface point from its triangle and barycentrics: position, unit normal
// (interpolated; the face's where the vertex normals cancel), both turned to face the eye,
// the direction to the eye, k_d and w(θ)'s scale before textures. Lanes past b.count
// repeat lane 0.
PHOSPHOR_LANES_INLINE void surface_points(const Prepared& sc, uint32_t features, SurfaceBatch& b) {
  const Geometry& g = *sc.geometry;
  for (int i = b.count; i < simd::kLanes; ++i) {
    b.triangle[i] = b.triangle[0];
    b.b1[i] = b.b1[0];
    b.b2[i] = b.b2[0];
  }
  V p0[3], p1[3], p2[3], n0[3], n1[3], n2[3];
  for (int i = 0; i < simd::kLanes; ++i) {
    const uint32_t* idx = &g.indices[3 * static_cast<size_t>(b.triangle[i])];
    for (int c = 0; c < 3; ++c) {
      p0[c][i] = g.positions[idx[0]][c];
      p1[c][i] = g.positions[idx[1]][c];
      p2[c][i] = g.positions[idx[2]][c];
      n0[c][i] = g.normals[idx[0]][c];
      n1[c][i] = g.normals[idx[1]][c];
      n2[c][i] = g.normals[idx[2]][c];
    }
  }
  const V b0 = (1.0 - b.b1) - b.b2;
  V e1[3], e2[3], p[3], face[3], n[3], to_eye[3];
  for (int c = 0; c < 3; ++c) {
    e1[c] = p1[c] - p0[c];
    e2[c] = p2[c] - p0[c];
    p[c] = (p0[c] + b.b1 * e1[c]) + b.b2 * e2[c];
    n[c] = (b0 * n0[c] + b.b1 * n1[c]) + b.b2 * n2[c];
    to_eye[c] = sc.eye[c] - p[c];
  }
  simd::cross(e1, e2, face);
  // One normalisation of the face serves both the normal's fallback and, turned, the
  // shadows' face normal (−f·s is −(f·s) exactly).
  const V face2 = simd::dot(face, face);
  const M face_ok = (face2 > 1e-300) & (face2 < 1e300);
  const V face_inv = 1.0 / simd::vsqrt(face2);
  V unit_face[3], face_or_z[3];
  for (int c = 0; c < 3; ++c) {
    unit_face[c] = face[c] * face_inv;
    face_or_z[c] = simd::select(face_ok, unit_face[c], simd::splat(c == 2 ? 1.0 : 0.0));
  }
  simd::unit_or(n, face_or_z);
  // Seen from behind, a surface shows its other side.
  const M behind = simd::dot(face, to_eye) < 0.0;
  for (int c = 0; c < 3; ++c) {
    unit_face[c] = simd::select(behind, -unit_face[c], unit_face[c]);
    n[c] = simd::select(behind, -n[c], n[c]);
  }
  b.px = p[0], b.py = p[1], b.pz = p[2];
  b.nx = n[0], b.ny = n[1], b.nz = n[2];
  const PreparedMaterial& m = *b.material;
  if ((features & kSpecular) != 0) {
    // With a bump map, apply_textures() normalises it (its fallback is the bumped normal).
    if ((features & kBump) == 0 || !m.bump) simd::unit_or(to_eye, n);
    b.vx = to_eye[0], b.vy = to_eye[1], b.vz = to_eye[2];
  }
  for (int c = 0; c < ((features & kColour) ? 3 : 1); ++c) b.kd[c] = simd::splat(m.kd[c]);
  b.w_scale = simd::splat(1.0);
  if ((features & kShadows) != 0) {
    for (int c = 0; c < 3; ++c) b.face[c] = simd::select(face_ok, unit_face[c], n[c]);
  }
}

// The lanes' texture lookups: k_d times the pattern, w(θ)'s reflectivity factor, and the
// bump map's perturbed normals.
PHOSPHOR_LANES_INLINE void apply_textures(uint32_t features, SurfaceBatch& b) {
  const PreparedMaterial& m = *b.material;
  const V p[3] = {b.px, b.py, b.pz};
  if ((features & kTextures) != 0 && m.pattern) {
    V uv[2], s[3];
    map_uv(m.pattern_map, p, uv);
    if ((features & kColour) == 0) {
      sample(*m.pattern, uv[0], uv[1], 0, 1, s);
      b.kd[0] = b.kd[0] * s[0];
    } else {
      if (m.pattern->channels == 1) {
        sample(*m.pattern, uv[0], uv[1], 0, 1, s);
        s[1] = s[2] = s[0];
      } else {
        sample(*m.pattern, uv[0], uv[1], 0, 3, s);
      }
      for (int c = 0; c < 3; ++c) b.kd[c] = b.kd[c] * s[c];
    }
  }
  if ((features & kTextures) != 0 && m.reflectivity) {
    V uv[2];
    map_uv(m.reflectivity_map, p, uv);
    sample(*m.reflectivity, uv[0], uv[1], 0, 1, &b.w_scale);
  }
  if ((features & kBump) != 0 && m.bump) {
    V uv[2], pu[3], pv[3], slope[2];
    map_uv_frame(m.bump_map, p, uv, pu, pv);
    gradient(*m.bump, uv[0], uv[1], slope);
    V n[3] = {b.nx, b.ny, b.nz};
    bump_normal(n, pu, pv, slope[0] * m.bump_height, slope[1] * m.bump_height);
    b.nx = n[0], b.ny = n[1], b.nz = n[2];
    if ((features & kSpecular) != 0) {
      V v[3] = {b.vx, b.vy, b.vz};  // the direction to the eye until now
      simd::unit_or(v, n);
      b.vx = v[0], b.vy = v[1], b.vz = v[2];
    }
  }
}

template <bool kColourPath, bool kSpecular, bool kShadows>
PHOSPHOR_LANES_INLINE void light_loop(const Prepared& sc, const SurfaceBatch& b, V* out) {
  constexpr int kCh = kColourPath ? 3 : 1;
  const PreparedMaterial& m = *b.material;
  V diffuse[kCh], specular[kCh];
  for (int c = 0; c < kCh; ++c) diffuse[c] = specular[c] = simd::splat(0.0);
  const M none = simd::splat(0.0) != 0.0;
  const M in_use = simd::lane_index() < static_cast<double>(b.count);  // lanes [0, count)
  for (const PreparedLight& light : sc.lights) {
    V ld[kCh], ls[kCh];
    for (int c = 0; c < kCh; ++c) ld[c] = ls[c] = simd::splat(0.0);
    // Lanes that test every sample against the shadow polyhedra. Whole-vector values where
    // the light decides for all lanes: lane-by-lane stores read back as one vector stall
    // the load (no store forwarding), and this runs per light and batch.
    M per_sample = none;
    if constexpr (kShadows) {
      if (light.per_sample_test) {
        per_sample = in_use;
      } else if (light.pattern) {
        for (int i = 0; i < b.count; ++i) per_sample[i] = light.pattern->covers(b.object[i]) ? 0 : -1;
      }
    }
    const std::vector<LightSample>& samples = *light.samples;
    for (size_t s = 0; s < samples.size(); ++s) {
      const LightSample& smp = samples[s];
      V lx, ly, lz, falloff;
      M valid = simd::splat(0.0) == 0.0;
      if (smp.directional) {
        lx = simd::splat(smp.position.x);
        ly = simd::splat(smp.position.y);
        lz = simd::splat(smp.position.z);
        falloff = simd::splat(1.0);
      } else {
        const V dx = smp.position.x - b.px, dy = smp.position.y - b.py, dz = smp.position.z - b.pz;
        const V d2 = dx * dx + dy * dy + dz * dz;
        const V d = simd::vsqrt(d2);
        // One division for 1/d and 1/(d + d0): where d² > 1e-200 (the other lanes are redone
        // below), d·(d + d0) lies in (1e-200, 1e43) (coordinates within ±1e12, d0 ≤ 1e30).
        const V den = d + smp.d0;
        const V inverse = 1.0 / (d * den);
        const V inv_d = den * inverse;
        lx = dx * inv_d;
        ly = dy * inv_d;
        lz = dz * inv_d;
        falloff = d * inverse;
        const M tiny = ~(d2 > 1e-200);
        if (simd::any(tiny)) {  // a point (almost) on the light: incidence() rescales first
          for (int i = 0; i < simd::kLanes; ++i) {
            if (!tiny[i]) continue;
            const Incidence in = incidence(smp, {b.px[i], b.py[i], b.pz[i]});
            lx[i] = in.to_light.x;
            ly[i] = in.to_light.y;
            lz[i] = in.to_light.z;
            falloff[i] = in.falloff;
            valid[i] = in.valid ? -1 : 0;
          }
        }
      }
      const V n_dot_l = b.nx * lx + b.ny * ly + b.nz * lz;
      M lit = valid & (n_dot_l > 0.0);
      if constexpr (kShadows) {
        const M test = lit & per_sample;
        if (simd::any(test)) lit &= ~light.polyhedra[s]->shadowed({b.px, b.py, b.pz}, b.triangle, test);
      }
      if (!simd::any(lit)) continue;
      const V lambert = simd::select(lit, falloff * n_dot_l, simd::splat(0.0));
      for (int c = 0; c < kCh; ++c) ld[c] += smp.intensity[c] * lambert;
      if constexpr (kSpecular) {
        if (m.has_specular) {
          const V two_n_dot_l = 2.0 * n_dot_l;
          const V ex = (two_n_dot_l * b.nx - lx) - b.vx;
          const V ey = (two_n_dot_l * b.ny - ly) - b.vy;
          const V ez = (two_n_dot_l * b.nz - lz) - b.vz;
          const V power = simd::cos_power(0.5 * (ex * ex + ey * ey + ez * ez), m.exponent);
          const M shines = lit & (power != 0.0);
          if (simd::any(shines)) {
            const V w = specular_w(m.curve, n_dot_l) * b.w_scale;
            const V highlight = simd::select(shines, (falloff * w) * power, simd::splat(0.0));
            for (int c = 0; c < kCh; ++c) ls[c] += smp.intensity[c] * highlight;
          }
        }
      }
    }
    if constexpr (kShadows) {
      if (light.map || light.pattern) {
        M adds = none;  // visibility only where this light adds something (0·V = 0 either way)
        for (int c = 0; c < kCh; ++c) adds |= (ld[c] != 0.0) | (ls[c] != 0.0);
        adds &= in_use;
        V vis = simd::splat(1.0);
        if (light.map) {
          if (simd::any(adds)) vis = light.map->visibility({b.px, b.py, b.pz}, b.face, adds);
        } else {
          for (int i = 0; i < b.count; ++i) {
            if (adds[i] && light.pattern->covers(b.object[i])) vis[i] = light.pattern->visibility(b.object[i], {b.px[i], b.py[i], b.pz[i]});
          }
        }
        for (int c = 0; c < kCh; ++c) {
          ld[c] = ld[c] * vis;
          ls[c] = ls[c] * vis;
        }
      }
    }
    for (int c = 0; c < kCh; ++c) {
      diffuse[c] += ld[c];
      specular[c] += ls[c];
    }
  }
  for (int c = 0; c < kCh; ++c) out[c] = b.kd[c] * (sc.ambient[c] + diffuse[c]) + specular[c];
}

PHOSPHOR_KERNEL_CLONES void shade_lanes(const Prepared& sc, uint32_t features, int variant, SurfaceBatch& b, V* out) {
  surface_points(sc, features, b);
  apply_textures(features, b);
  switch (variant) {
    case 0: return light_loop<false, false, false>(sc, b, out);
    case 1: return light_loop<true, false, false>(sc, b, out);
    case 2: return light_loop<false, true, false>(sc, b, out);
    case 3: return light_loop<true, true, false>(sc, b, out);
    case 4: return light_loop<false, false, true>(sc, b, out);
    case 5: return light_loop<true, false, true>(sc, b, out);
    case 6: return light_loop<false, true, true>(sc, b, out);
    default: return light_loop<true, true, true>(sc, b, out);
  }
}

}  // namespace

void shade_batch(const Prepared& sc, uint32_t features, SurfaceBatch& b, V out[3]) {
  const int variant = ((features & kColour) ? 1 : 0) | ((features & kSpecular) ? 2 : 0) | ((features & kShadows) ? 4 : 0);
  shade_lanes(sc, features, variant, b, out);
}

}  // namespace phosphor::shade
