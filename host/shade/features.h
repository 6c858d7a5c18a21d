// The optional stages of the shading model a scene can use. The renderer derives the set
// from the scene; the low bits select a shading kernel compiled for exactly that set
// (renderer.cpp), the others switch whole passes on or off.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "host/shade/scene.h"

namespace phosphor::shade {

enum Feature : uint32_t {
  // Kernel template parameters (per-pixel work).
  kSpecular = 1u << 0,        // w(θ)·cosⁿφ of some material
  kSpecularCurve = 1u << 1,   // w(θ) from a table or Fresnel (not a constant)
  kTextures = 1u << 2,        // pattern or reflectivity maps
  kBump = 1u << 3,            // bump maps
  kShadows = 1u << 4,         // any light with shadows
  kColour = 1u << 5,          // colours with unequal components
  kKernelBits = (1u << 6) - 1,
  // Passes and light kinds.
  kPointLights = 1u << 8,
  kDirectionalLights = 1u << 9,
  kDistributedLights = 1u << 10,
  kShadowMaps = 1u << 11,
  kShadowPolyhedra = 1u << 12,
  kShadowPatterns = 1u << 13,
  kTransparency = 1u << 14,
  kRefraction = 1u << 15,
  kAmbient = 1u << 16,
  kAllFeatures = kKernelBits | (((1u << 17) - 1) & ~((1u << 8) - 1)),
};

uint32_t scene_features(const Scene& scene);
// Names of the set bits ("specular", "shadow_maps", ...), in a fixed order.
std::vector<std::string> feature_names(uint32_t features);
// Every feature name, in the same order.
std::vector<std::string> all_feature_names();

}  // namespace phosphor::shade
