// Checks every value of a Scene before anything is allocated or drawn. Messages name the
// field JSON-path style ("$.lights[2].d0"), say what is wrong and how to fix it.
#pragma once

#include <cstddef>

#include "host/shade/scene.h"

namespace phosphor::shade {

inline constexpr double kMaxCoordinate = 1e12;   // |x| of any position
inline constexpr double kMaxIntensity = 1e30;    // I_p, I_a
inline constexpr double kMaxExponent = 1e7;      // n of cosⁿφ
inline constexpr double kMaxReflectivity = 1e6;  // k_d, w(θ) components
inline constexpr int kMaxLightSamples = 4096;
inline constexpr int kMaxShadowMapSize = 8192;
inline constexpr int kMaxPatternSize = 4096;
inline constexpr int kMaxTextureSide = 8192;
inline constexpr size_t kMaxTextureTexels = 64u << 20;  // all textures together
inline constexpr int kMaxSphereTriangles = 4'000'000;

// Throws Error(kInvalidInput) naming the first bad value.
void validate(const Scene& scene);
void validate_camera(const Camera& camera);

}  // namespace phosphor::shade
