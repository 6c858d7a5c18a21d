#include "host/shade/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "driver/error.h"
#include "host/shade/lighting.h"
#include "host/shade/scene_json.h"
#include "host/shade/texture.h"

namespace phosphor::shade {
namespace {

// docs/scenes/full.json (every feature) with smaller shadow data, so tests stay fast.
Scene full_scene() {
  const char* root = std::getenv("PHOSPHOR_SOURCE_DIR");
  Scene s = load_scene(std::string(root ? root : ".") + "/docs/scenes/full.json");
  for (Light& l : s.lights) {
    l.shadow_map_size = 256;
    l.pattern_size = 32;
    l.samples = std::min(l.samples, 4);
  }
  for (Sphere& sp : s.spheres) sp.triangles = 2000;
  return s;
}

// A floor plane (checker or plain) under a point light, seen from above at an angle.
Scene floor_scene() {
  Scene s;
  s.camera.eye = {0, 3, 3};
  s.camera.target = {0, 0, 0};
  s.ambient = Rgb{0.1};
  Material floor;
  floor.kd = Rgb{0.8};
  Material ball;
  ball.kd = Rgb{0.5};
  ball.specular.constant = 0.4;
  ball.exponent = 30;
  s.materials = {floor, ball};
  s.lights = {point_light({0.5, 4, 0.5}, 4.0, 1.0)};
  s.planes = {Plane{{0, 0, 0}, {0, 1, 0}, 4.0, 0}};
  s.spheres = {Sphere{{0, 0.6, 0}, 0.5, 1, 4000}};
  return s;
}

RenderOptions threads(int n) {
  RenderOptions o;
  o.threads = n;
  return o;
}

TEST(Renderer, PixelMatchesTheHandComputedModel) {
  // A plane facing the camera straight on; the centre pixel sees the point (0, 0, 0).
  Scene s;
  s.camera.eye = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.ambient = Rgb{0.2};
  Material m;
  m.kd = Rgb{0.5};
  m.specular.constant = 0.3;
  m.exponent = 10;
  s.materials = {m};
  s.lights = {point_light({0, 3, 4}, 2.0, 1.0)};
  s.planes = {Plane{{0, 0, 0}, {0, 0, 1}, 3.0, 0}};
  const Frame<float> f = render(s, 64, 64);
  // Pixel (32, 32) samples the centre (32.5, 32.5): slightly off the origin.
  const double px = (32.5 / 64 * 2 - 1) * std::tan(22.5 * M_PI / 180) * 5;
  const double py = -(32.5 / 64 * 2 - 1) * std::tan(22.5 * M_PI / 180) * 5;
  const SurfacePoint p{{px, py, 0}, {0, 0, 1}};
  const double expected = intensity(m, light_samples(s.lights[0]), s.ambient, p, s.camera.eye).r;
  EXPECT_NEAR(f.at(32, 32), expected, 1e-5);
  // By hand at the origin: d = 5, N·L = 0.8, R = (0, -0.6, 0.8), V = (0,0,1): cos φ = 0.8.
  const double by_hand = 0.5 * 0.2 + 2.0 / 6.0 * (0.5 * 0.8 + 0.3 * std::pow(0.8, 10));
  EXPECT_NEAR(f.at(32, 32), by_hand, 2e-3);
}

TEST(Renderer, SpecialisedKernelsMatchTheAllFeaturesPathExactly) {
  Scene textured = floor_scene();
  textured.textures = {Texture{"t", 2, 1, 1, {0.25f, 1.0f}}};
  textured.materials[0].pattern.texture = 0;
  textured.lights[0].shadow = ShadowKind::kPolyhedra;
  Scene colour = floor_scene();
  colour.lights[0].intensity = {3.0, 2.0, 1.0};
  for (const Scene& s : {default_scene(), floor_scene(), textured, colour, full_scene()}) {
    Renderer r(s);  // shadow data is built once and shared by both paths
    for (bool rgb : {false, true}) {
      RenderOptions o;
      o.colour = rgb;
      RenderStats fast, all;
      const Frame<float> a = r.render(96, 72, o, &fast);
      o.force_all_features = true;
      const Frame<float> b = r.render(96, 72, o, &all);
      EXPECT_EQ(all.kernel, static_cast<uint32_t>(kKernelBits));
      ASSERT_EQ(a.samples().size(), b.samples().size());
      size_t differ = 0;
      for (size_t i = 0; i < a.samples().size(); ++i) differ += a.samples()[i] != b.samples()[i];
      EXPECT_EQ(differ, 0u) << "kernel " << fast.kernel << (rgb ? " colour" : " grey");
    }
  }
}

TEST(Renderer, UnusedStagesAreSkippedAndReported) {
  RenderStats st;
  render(default_scene(), 64, 48, {}, &st);
  EXPECT_EQ(st.kernel, static_cast<uint32_t>(kSpecular));
  EXPECT_EQ(st.features & (kShadows | kTextures | kBump | kTransparency | kColour), 0u);
  int skipped = 0;
  for (const RenderStage& s : st.stages) skipped += !s.ran;
  EXPECT_EQ(skipped, 4) << "shadow maps, polyhedra, patterns and transparency";
  RenderStats full;
  render(full_scene(), 64, 48, {}, &full);
  EXPECT_EQ(full.features, static_cast<uint32_t>(kAllFeatures)) << "the docs scene uses every feature";
}

TEST(Renderer, ThreadsDoNotChangeTheImage) {
  const Scene s = full_scene();
  EXPECT_EQ(render(s, 80, 60, threads(1), nullptr), render(s, 80, 60, threads(3), nullptr));
  // Enough transparent triangles that the depth sort runs in three runs and merges them.
  Scene fine = s;
  for (Sphere& sp : fine.spheres) sp.triangles = 8000;
  RenderStats st;
  EXPECT_EQ(render(fine, 80, 60, threads(1), nullptr), render(fine, 80, 60, threads(3), &st));
  EXPECT_GT(st.transparent_fragments, 0u);
}

TEST(Renderer, RenderIntoReusesTheFrameAndMatchesRender) {
  Renderer r(full_scene());
  RenderOptions colour;
  colour.colour = true;
  const Frame<float> expected = r.render(80, 60, colour);
  // A frame of the right size full of stale values: reused in place, every sample rewritten.
  Frame<float> frame(80, 60, 3, 7.0f);
  const float* storage = frame.samples().data();
  RenderStats st;
  r.render_into(frame, 80, 60, colour, &st);
  EXPECT_EQ(frame.samples().data(), storage) << "same size: no new allocation";
  EXPECT_EQ(frame, expected);
  EXPECT_GT(st.transparent_fragments, 0u);
  // A frame of another size or channel count is resized to the request.
  const Frame<float> grey = r.render(40, 30);
  r.render_into(frame, 40, 30);
  EXPECT_EQ(frame, grey);
  Frame<float> empty;
  r.render_into(empty, 80, 60, colour);
  EXPECT_EQ(empty, expected);
  // Bad sizes are rejected as by render(), and leave the frame alone.
  EXPECT_THROW(r.render_into(frame, 0, 30), Error);
  EXPECT_EQ(frame, grey);
}

TEST(Renderer, ColourFrameAndLuminance) {
  Scene s = floor_scene();
  s.lights[0].intensity = {4.0, 0.0, 0.0};
  RenderOptions o;
  o.colour = true;
  const Frame<float> c = render(s, 32, 32, o, nullptr);
  const Frame<float> grey = render(s, 32, 32);
  ASSERT_EQ(c.channels(), 3);
  const float r = c.at(16, 28, 0), g = c.at(16, 28, 1);
  EXPECT_GT(r, g) << "red light";
  EXPECT_NEAR(grey.at(16, 28), 0.2126 * c.at(16, 28, 0) + 0.7152 * c.at(16, 28, 1) + 0.0722 * c.at(16, 28, 2), 1e-6);
}

// Fraction of floor pixels darker than `frac` of the unshadowed image.
double shadowed_fraction(const Frame<float>& lit, const Frame<float>& shadowed, double frac) {
  size_t n = 0, dark = 0;
  for (size_t i = 0; i < lit.samples().size(); ++i) {
    if (lit.samples()[i] <= 0) continue;
    ++n;
    dark += shadowed.samples()[i] < frac * lit.samples()[i];
  }
  return static_cast<double>(dark) / n;
}

TEST(Renderer, ThreeShadowKindsAgree) {
  Scene s = floor_scene();
  const Frame<float> lit = render(s, 128, 96);
  Frame<float> f[3];
  const ShadowKind kinds[3] = {ShadowKind::kMap, ShadowKind::kPolyhedra, ShadowKind::kPattern};
  for (int k = 0; k < 3; ++k) {
    s.lights[0].shadow = kinds[k];
    s.lights[0].pattern_size = 512;
    f[k] = render(s, 128, 96);
    const double frac = shadowed_fraction(lit, f[k], 0.6);
    EXPECT_GT(frac, 0.015) << "kind " << k << " casts a visible shadow";
    EXPECT_LT(frac, 0.3);
    for (size_t i = 0; i < lit.samples().size(); ++i) ASSERT_LE(f[k].samples()[i], lit.samples()[i] + 1e-6f);
  }
  // Polyhedra are exact: the other two differ from them only along the shadow's edge.
  for (int k : {0, 2}) {
    size_t differ = 0;
    for (size_t i = 0; i < lit.samples().size(); ++i) differ += std::abs(f[k].samples()[i] - f[1].samples()[i]) > 0.05f;
    EXPECT_LT(differ, lit.samples().size() / 100) << "kind " << k;
  }
  // Just under the sphere the floor is in umbra: ambient only.
  const float umbra = f[1].at(64, 50);
  EXPECT_NEAR(umbra, 0.8 * 0.1, 1e-4) << "polyhedra: no light reaches the umbra";
}

TEST(Renderer, ShadowMapHasNoAcneOnAnOpenFloor) {
  Scene s = floor_scene();
  s.spheres.clear();
  const Frame<float> lit = render(s, 96, 72);
  s.lights[0].shadow = ShadowKind::kMap;
  const Frame<float> mapped = render(s, 96, 72);
  EXPECT_EQ(lit, mapped) << "nothing occludes the floor, so the map must not darken it";
  s.lights[0].shadow = ShadowKind::kPolyhedra;
  EXPECT_EQ(lit, render(s, 96, 72));
}

TEST(Renderer, DistributedLightGivesAPenumbra) {
  Scene s = floor_scene();
  Light area;
  area.kind = Light::Kind::kRectangle;
  area.position = {0.5, 4, 0.5};
  area.edge_u = {1.5, 0, 0};
  area.edge_v = {0, 0, 1.5};
  area.intensity = Rgb{4.0};
  area.samples = 9;
  area.shadow = ShadowKind::kPattern;
  area.pattern_size = 128;
  s.lights = {area};
  Scene hard = s;
  hard.lights = {point_light({0.5, 4, 0.5}, 4.0, 1.0)};
  hard.lights[0].shadow = ShadowKind::kPolyhedra;
  const Frame<float> soft = render(s, 96, 72);
  s.lights[0].shadow = ShadowKind::kNone;
  const Frame<float> lit = render(s, 96, 72);
  // Count partially lit floor pixels (between 15 % and 85 % of the unshadowed value).
  auto partial = [&](const Frame<float>& f, const Frame<float>& ref) {
    size_t n = 0;
    for (size_t i = 0; i < f.samples().size(); ++i) {
      const double amb = 0.08, a = f.samples()[i] - amb, b = ref.samples()[i] - amb;
      if (b > 0.05 && a > 0.15 * b && a < 0.85 * b) ++n;
    }
    return n;
  };
  s.lights[0].shadow = ShadowKind::kPolyhedra;
  const Frame<float> soft_exact = render(s, 96, 72);
  EXPECT_GT(partial(soft, lit), 3 * partial(render(hard, 96, 72), render(floor_scene(), 96, 72)) + 15);
  EXPECT_GT(partial(soft_exact, lit), 15u) << "per-pixel polyhedra per sample: soft too";
}

TEST(Renderer, ShadowPatternsAreReusedForANewViewpoint) {
  Scene s = floor_scene();
  s.lights[0].shadow = ShadowKind::kPattern;
  Renderer r(s);
  RenderStats first, second;
  r.render(64, 48, {}, &first);
  Camera moved = s.camera;
  moved.eye = {2.5, 2.0, -2.0};
  r.set_camera(moved);
  const Frame<float> again = r.render(64, 48, {}, &second);
  auto stage = [](const RenderStats& st, const std::string& name) {
    for (const RenderStage& x : st.stages)
      if (x.name == name) return x;
    return RenderStage{};
  };
  EXPECT_TRUE(stage(first, "shadow_patterns").ran);
  EXPECT_FALSE(stage(second, "shadow_patterns").ran);
  EXPECT_NE(stage(second, "shadow_patterns").note.find("reused"), std::string::npos);
  Scene fresh = s;
  fresh.camera = moved;
  EXPECT_EQ(again, render(fresh, 64, 48)) << "the cached pattern is valid from the new viewpoint";
}

TEST(Renderer, TransparencyBlendsSurfaceAndBackground) {
  Scene s = floor_scene();
  s.spheres[0].material = 1;
  const Frame<float> opaque = render(s, 64, 48);
  Scene without = s;
  without.spheres.clear();
  const Frame<float> behind = render(without, 64, 48);
  s.materials[1].transparent = true;
  s.materials[1].r = 0.3;
  RenderStats st;
  const Frame<float> glass = render(s, 64, 48, {}, &st);
  EXPECT_GT(st.transparent_fragments, 0u);
  // Where the sphere's front is the only transparent layer over the floor... the sphere has two
  // walls: I = r·I_front + (1 − r)·(r·I_back + (1 − r)·I_floor). Check the bounds and the mix.
  // The pixel where the sphere and the floor behind it differ most.
  int x = 0, y = 0;
  float best = 0;
  for (int yy = 0; yy < 48; ++yy)
    for (int xx = 0; xx < 64; ++xx)
      if (std::abs(opaque.at(xx, yy) - behind.at(xx, yy)) > best) {
        best = std::abs(opaque.at(xx, yy) - behind.at(xx, yy));
        x = xx;
        y = yy;
      }
  ASSERT_GT(best, 0.05f);
  const float f = glass.at(x, y);
  EXPECT_NE(f, opaque.at(x, y));
  EXPECT_NE(f, behind.at(x, y));
  // With r = 1 the glass is opaque again; with r = 0 it vanishes.
  s.materials[1].r = 1.0;
  EXPECT_NEAR(render(s, 64, 48).at(x, y), opaque.at(x, y), 1e-6);
  s.materials[1].r = 0.0;
  EXPECT_NEAR(render(s, 64, 48).at(x, y), behind.at(x, y), 1e-6);
}

TEST(Renderer, PatternTextureScalesKd) {
  Scene s = floor_scene();
  s.spheres.clear();
  s.lights.clear();  // ambient only: I = k_d·T(u,v)·I_a
  s.textures = {checker_texture("c", 64, 2, 0.25f, 1.0f)};
  s.materials[0].pattern.texture = 0;
  s.materials[0].pattern.mapping.scale = {100.0, 100.0};  // one square covers the whole view
  s.materials[0].pattern.mapping.offset = {0.25, 0.25};    // inside the low square
  EXPECT_NEAR(render(s, 16, 16).at(8, 8), 0.8 * 0.25 * 0.1, 1e-6);
  s.materials[0].pattern.mapping.offset = {0.75, 0.25};  // inside the high square
  EXPECT_NEAR(render(s, 16, 16).at(8, 8), 0.8 * 1.0 * 0.1, 1e-6);
  // A fine checker: the pattern shows as alternating squares.
  s.materials[0].pattern.mapping.scale = {1.0, 1.0};
  s.materials[0].pattern.mapping.offset = {0.0, 0.0};
  const Frame<float> f = render(s, 64, 64);
  float lo = 1, hi = 0;
  for (float v : f.samples()) {
    if (v <= 0) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_NEAR(lo, 0.02, 1e-6);
  EXPECT_NEAR(hi, 0.08, 1e-6);
}

TEST(Renderer, BumpMapAltersTheNormal) {
  Scene s = floor_scene();
  s.spheres.clear();
  const Frame<float> flat = render(s, 64, 48);
  s.textures = {noise_texture("n", 64, 8, 1)};
  s.materials[0].bump.texture = 0;
  s.materials[0].bump.mapping.scale = {1.0, 1.0};
  s.materials[0].bump_height = 0.02;
  const Frame<float> bumpy = render(s, 64, 48);
  double diff = 0;
  for (size_t i = 0; i < flat.samples().size(); ++i) diff += std::abs(flat.samples()[i] - bumpy.samples()[i]);
  EXPECT_GT(diff / flat.samples().size(), 1e-3);
  s.materials[0].bump_height = 0.0;
  EXPECT_EQ(render(s, 64, 48), flat) << "zero height: no change";
}

TEST(Renderer, DirectionalLightHasNoFalloffAcrossTheFloor) {
  Scene s = floor_scene();
  s.spheres.clear();
  Light sun;
  sun.kind = Light::Kind::kDirectional;
  sun.direction = {0, -1, 0};
  sun.intensity = Rgb{0.5};
  s.lights = {sun};
  const Frame<float> f = render(s, 64, 48);
  EXPECT_NEAR(f.at(10, 40), f.at(50, 15), 1e-6);
  EXPECT_NEAR(f.at(10, 40), 0.8 * (0.1 + 0.5), 1e-6);
}

TEST(Renderer, NothingNonFiniteLeavesTheShader) {
  std::vector<Scene> scenes;
  Scene s = floor_scene();
  for (double n : {0.0, 1.0, 1e6, 1e7}) {
    s.materials[1].exponent = n;
    scenes.push_back(s);
  }
  s = floor_scene();
  s.lights = {point_light({0, 0, 0}, 1e30, 0.0)};  // on the floor, d0 = 0, huge I_p
  s.lights[0].shadow = ShadowKind::kPolyhedra;
  scenes.push_back(s);
  for (double scale : {1e-6, 1e6}) {
    Scene t = floor_scene();
    t.camera.eye *= scale;
    t.camera.near_plane *= scale;
    t.camera.far_plane *= scale;
    t.lights[0].position *= scale;
    t.lights[0].d0 *= scale;
    t.lights[0].intensity *= scale;  // I_p/(d + d0) scales as 1/scale
    t.lights[0].shadow = ShadowKind::kMap;
    t.planes[0].half_size *= scale;
    t.spheres[0].center *= scale;
    t.spheres[0].radius *= scale;
    scenes.push_back(t);
  }
  for (const Scene& sc : scenes) {
    RenderStats st;
    const Frame<float> f = render(sc, 48, 36, {}, &st);
    for (float v : f.samples()) ASSERT_TRUE(std::isfinite(v) && v >= 0);
  }
  // The scaled scenes look the same as the unit one.
  Scene unit = floor_scene();
  unit.lights[0].shadow = ShadowKind::kMap;
  const Frame<float> a = render(unit, 48, 36);
  const Frame<float> b = render(scenes[scenes.size() - 2], 48, 36);
  double worst = 0;
  for (size_t i = 0; i < a.samples().size(); ++i) worst = std::max<double>(worst, std::abs(a.samples()[i] - b.samples()[i]));
  EXPECT_LT(worst, 0.05);
}

TEST(Renderer, ObjMeshesWithDegenerateFacesAndMissingNormals) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("phosphor_obj_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream o(dir / "m.obj");
    o << "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv 0 0 0\n"
         "vn 0 0 0\n"
         "f 1 3 2\nf 1 4 3\n"  // no normals: filled from faces
         "f 1 1 2\n"           // degenerate
         "f 5//1 2//1 3//1\n";  // zero-length normal
  }
  {
    std::ofstream o(dir / "scene.json");
    o << R"({"camera": {"eye": [0, 3, 3], "target": [0, 0, 0]}, "lights": [{"position": [0, 3, 0]}],
             "meshes": [{"obj": "m.obj", "scale": 2}]})";
  }
  const Scene s = load_scene((dir / "scene.json").string());
  const Frame<float> f = render(s, 32, 32);
  for (float v : f.samples()) ASSERT_TRUE(std::isfinite(v));
  EXPECT_GT(f.at(16, 16), 0.1f) << "the quad is lit from above";
  {
    std::ofstream o(dir / "bad.obj");
    o << "v 0 0 0\nf 1 2 3\n";
  }
  Scene bad = s;
  bad.meshes[0].path = "bad.obj";
  EXPECT_THROW(render(bad, 8, 8), Error);
  bad.meshes[0].path = "missing.obj";
  try {
    render(bad, 8, 8);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.obj"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace phosphor::shade
