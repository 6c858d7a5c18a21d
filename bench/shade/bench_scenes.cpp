#include "bench/shade/bench_scenes.h"

#include "host/shade/scene_json.h"
#include "host/shade/texture.h"

#include <string>
#include <utility>

namespace phosphor::bench {

namespace {
// A material with constant w(θ).
shade::Material phong(std::string name, shade::Rgb kd, double w, double n) {
  shade::Material m;
  m.name = std::move(name);
  m.kd = kd;
  m.specular.constant = w;
  m.exponent = n;
  return m;
}
}  // namespace

shade::Scene lit_sphere(int triangles) {
  shade::Scene s;
  s.camera = {{0, 0, 3.2}, {0, 0, 0}, {0, 1, 0}, 45, 0.1, 20};
  s.ambient = shade::Rgb{0.15};
  s.materials = {phong("sphere", {0.7, 0.3, 0.2}, 0.5, 40)};
  s.lights = {shade::point_light({2, 2, 4.2}, 3.0, 0.5)};
  s.spheres = {shade::Sphere{{0, 0, 0}, 1.0, 0, triangles}};
  return s;
}

shade::Scene featureless() {
  shade::Scene s = shade::default_scene();
  for (auto& m : s.materials) m.specular.constant = 0.0;
  return s;
}

namespace {

// The S2 layout: a 3×3 grid of spheres on a square plane, the camera above and in front.
shade::Scene s2_geometry() {
  shade::Scene s;
  s.camera = {{0.0, 3.4, 7.6}, {0.0, 0.35, 0.0}, {0, 1, 0}, 45, 0.1, 40};
  s.ambient = shade::Rgb{0.05};
  s.materials = {phong("floor", shade::Rgb{0.7}, 0.2, 30), phong("sphere0", {0.8, 0.35, 0.25}, 0.4, 60),
                 phong("sphere1", {0.3, 0.7, 0.35}, 0.4, 60), phong("sphere2", {0.3, 0.45, 0.85}, 0.4, 60)};
  s.planes = {shade::Plane{{0, 0, 0}, {0, 1, 0}, 4.0, 0}};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      // 10000 requested gives 50 stacks × 100 slices = 9800 triangles, 88.2k for the nine.
      s.spheres.push_back(shade::Sphere{{1.6 * (col - 1), 0.55, 1.6 * (row - 1)}, 0.55, 1 + (row + col) % 3, 10000});
    }
  }
  s.lights = {shade::point_light({3.0, 6.0, 3.0}, 6.0, 2.0)};
  s.lights[0].intensity = {6.0, 5.7, 5.2};
  return s;
}

}  // namespace

shade::Scene reference_s2_featureless() { return s2_geometry(); }

shade::Scene reference_s2() {
  shade::Scene s = s2_geometry();
  // A smooth pattern (value noise, 8 cells per side) rather than a checkerboard: minified
  // without mipmaps (both renderers filter bilinearly), a texel-sharp edge turns the two
  // rasterizers' different sub-pixel rounding into several LSB near silhouettes.
  s.textures = {shade::noise_texture("marble", 512, 8, 5), shade::noise_texture("grain", 512, 32, 11)};
  shade::Mapping floor_uv;  // planar on the floor: one texture repeat per 2 world units
  floor_uv.scale = {2.0, 2.0};
  shade::Mapping sphere_uv;  // spherical, poles on the sides (seen edge-on from the camera)
  sphere_uv.kind = shade::Mapping::Kind::kSpherical;
  sphere_uv.axis = {1, 0, 0};
  sphere_uv.reference = {0, 1, 0};
  sphere_uv.repeat = {4, 2};
  for (size_t i = 0; i < s.materials.size(); ++i) {
    shade::Material& m = s.materials[i];
    m.specular.kind = shade::SpecularCurve::Kind::kFresnel;  // w(θ) = F(θ), ior 1.5 floor, 2.2 spheres
    m.specular.ior = i == 0 ? 1.5 : 2.2;
    m.specular.scale = 1.0;
    m.pattern.texture = 0;
    m.bump.texture = 1;
    m.bump_height = 0.004;
  }
  s.materials[0].pattern.mapping = floor_uv;
  s.materials[0].bump.mapping = floor_uv;
  for (size_t i = 1; i < s.materials.size(); ++i) {
    s.materials[i].pattern.mapping = sphere_uv;
    shade::Mapping bump_uv = sphere_uv;
    bump_uv.repeat = {2, 1};
    s.materials[i].bump.mapping = bump_uv;
  }
  shade::Material glass;
  glass.name = "glass";
  glass.kd = {0.25, 0.35, 0.4};
  glass.specular.kind = shade::SpecularCurve::Kind::kFresnel;
  glass.specular.ior = 1.5;
  glass.exponent = 200;
  glass.transparent = true;
  glass.r = 0.35;
  s.materials.push_back(glass);
  s.spheres.push_back(shade::Sphere{{0.8, 0.75, 2.9}, 0.75, static_cast<int>(s.materials.size()) - 1, 10000});
  s.lights[0].shadow = shade::ShadowKind::kMap;
  s.lights[0].shadow_map_size = 2048;
  s.lights.push_back(shade::point_light({-4.0, 3.0, 2.0}, 1.0, 2.0));
  s.lights.back().intensity = {1.5, 1.6, 1.9};
  s.lights.push_back(shade::point_light({0.0, 2.5, -5.0}, 1.0, 2.0));
  s.lights.back().intensity = {1.3, 1.1, 0.9};
  s.lights.push_back(shade::point_light({4.5, 1.5, 5.0}, 1.0, 2.0));
  s.lights.back().intensity = {1.0, 1.2, 1.0};
  return s;
}

shade::Scene full_features() { return shade::load_scene(std::string(PHOSPHOR_SOURCE_DIR) + "/docs/scenes/full.json"); }

}  // namespace phosphor::bench
