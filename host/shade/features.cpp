#include "host/shade/features.h"

#include <utility>

namespace phosphor::shade {

namespace {
const std::pair<uint32_t, const char*> kNames[] = {
    {kAmbient, "ambient"},
    {kPointLights, "point_lights"},
    {kDirectionalLights, "directional_lights"},
    {kDistributedLights, "distributed_lights"},
    {kSpecular, "specular"},
    {kSpecularCurve, "specular_curve"},
    {kTextures, "textures"},
    {kBump, "bump_maps"},
    {kShadows, "shadows"},
    {kShadowMaps, "shadow_maps"},
    {kShadowPolyhedra, "shadow_polyhedra"},
    {kShadowPatterns, "shadow_patterns"},
    {kTransparency, "transparency"},
    {kRefraction, "refraction_shift"},
    {kColour, "colour"},
};

bool grey(const Rgb& c) { return c.r == c.g && c.g == c.b; }
}  // namespace

uint32_t scene_features(const Scene& s) {
  uint32_t f = 0;
  if (s.ambient != Rgb{0.0}) f |= kAmbient;
  if (!grey(s.ambient)) f |= kColour;
  for (const Material& m : s.materials) {
    const bool curve = m.specular.kind != SpecularCurve::Kind::kConstant;
    if (curve || m.specular.constant != 0.0) f |= kSpecular;
    if (curve) f |= kSpecularCurve;
    if (m.pattern.used() || m.reflectivity.used()) f |= kTextures;
    if (m.bump.used() && m.bump_height != 0.0) f |= kBump;
    if (m.transparent) f |= kTransparency;
    if (m.transparent && m.refraction_shift != 0.0) f |= kRefraction;
    if (!grey(m.kd)) f |= kColour;
    if (m.pattern.used() && s.textures[m.pattern.texture].channels == 3) f |= kColour;
  }
  for (const Light& l : s.lights) {
    if (l.kind == Light::Kind::kPoint) f |= kPointLights;
    else if (l.kind == Light::Kind::kDirectional) f |= kDirectionalLights;
    else f |= kDistributedLights;
    if (!grey(l.intensity)) f |= kColour;
    if (l.shadow != ShadowKind::kNone) f |= kShadows;
    if (l.shadow == ShadowKind::kMap) f |= kShadowMaps;
    if (l.shadow == ShadowKind::kPolyhedra) f |= kShadowPolyhedra;
    if (l.shadow == ShadowKind::kPattern) f |= kShadowPatterns;
  }
  return f;
}

std::vector<std::string> feature_names(uint32_t features) {
  std::vector<std::string> out;
  for (const auto& [bit, name] : kNames) {
    if (features & bit) out.emplace_back(name);
  }
  return out;
}

std::vector<std::string> all_feature_names() { return feature_names(kAllFeatures); }

}  // namespace phosphor::shade
