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

PHOSPHOR_LANES_INLINE void fill_unused_lanes(SurfaceBatch& b) {
  for (int i = b.count; i < simd::kLanes; ++i) {
    for (V* v : {&b.px, &b.py, &b.pz, &b.nx, &b.ny, &b.nz, &b.vx, &b.vy, &b.vz, &b.kd[0], &b.kd[1], &b.kd[2], &b.w_scale}) {
      (*v)[i] = (*v)[0];
    }
  }
}

// The lanes' texture lookups (prepare_lane() stored their coordinates): k_d times the
// pattern, w(θ)'s reflectivity factor, and the bump map's perturbed normals.
PHOSPHOR_LANES_INLINE void apply_textures(uint32_t features, SurfaceBatch& b) {
  const PreparedMaterial& m = *b.material;
  auto coordinates = [&](V (&uv)[2]) -> V (&)[2] {
    for (int i = b.count; i < simd::kLanes; ++i) uv[0][i] = uv[0][0], uv[1][i] = uv[1][0];
    return uv;
  };
  if ((features & kTextures) != 0 && m.pattern) {
    const V(&uv)[2] = coordinates(b.pattern_uv);
    V s[3];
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
    const V(&uv)[2] = coordinates(b.reflectivity_uv);
    sample(*m.reflectivity, uv[0], uv[1], 0, 1, &b.w_scale);
  }
  if ((features & kBump) != 0 && m.bump) {
    const V(&uv)[2] = coordinates(b.bump_uv);
    V g[2];
    gradient(*m.bump, uv[0], uv[1], g);
    for (int i = 0; i < b.count; ++i) {
      UvFrame frame;
      frame.pu = b.bump_pu[i];
      frame.pv = b.bump_pv[i];
      const glm::dvec3 n = bump_normal({b.nx[i], b.ny[i], b.nz[i]}, frame, glm::dvec2{g[0][i], g[1][i]} * m.bump_height);
      b.nx[i] = n.x;
      b.ny[i] = n.y;
      b.nz[i] = n.z;
      if ((features & kSpecular) != 0) {
        const glm::dvec3 v = safe_unit({b.vx[i], b.vy[i], b.vz[i]}, n);  // v held the direction to the eye
        b.vx[i] = v.x;
        b.vy[i] = v.y;
        b.vz[i] = v.z;
      }
    }
  }
}

template <bool kColourPath, bool kSpecular, bool kShadows>
PHOSPHOR_LANES_INLINE void light_loop(const Prepared& sc, const SurfaceBatch& b, V* out) {
  constexpr int kCh = kColourPath ? 3 : 1;
  const PreparedMaterial& m = *b.material;
  V diffuse[kCh], specular[kCh];
  for (int c = 0; c < kCh; ++c) diffuse[c] = specular[c] = simd::splat(0.0);
  for (const PreparedLight& light : sc.lights) {
    V ld[kCh], ls[kCh];
    for (int c = 0; c < kCh; ++c) ld[c] = ls[c] = simd::splat(0.0);
    M per_sample{};  // lanes that test every sample against the shadow polyhedra
    if constexpr (kShadows) {
      for (int i = 0; i < b.count; ++i) {
        per_sample[i] = (light.per_sample_test || (light.pattern && !light.pattern->covers(b.object[i]))) ? -1 : 0;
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
        lx = dx / d;
        ly = dy / d;
        lz = dz / d;
        const V den = d + smp.d0;
        falloff = 1.0 / simd::select(den > 1e-300, den, simd::splat(1e-300));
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
        M adds{};  // visibility only where this light adds something (0·V = 0 either way)
        for (int c = 0; c < kCh; ++c) adds |= (ld[c] != 0.0) | (ls[c] != 0.0);
        for (int i = b.count; i < simd::kLanes; ++i) adds[i] = 0;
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
  apply_textures(features, b);
  fill_unused_lanes(b);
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
