// Stiff and extreme cases of the shading core: the reflection model's terms at their
// limits, degenerate geometry, bad scene values, extreme scales and clip planes.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "driver/error.h"
#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"
#include "host/shade/renderer.h"
#include "host/shade/scene_json.h"
#include "host/shade/scene_validate.h"
#include "tests/stability/stability_case.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace phosphor::stability {

namespace {

using shade::LightSample;
using shade::Material;
using shade::Scene;
using shade::SurfacePoint;

// A material of the seed's model: grey k_d, constant w, exponent n.
Material material(double kd, double w, double n) {
  Material m;
  m.kd = shade::Rgb(kd);
  m.specular.kind = shade::SpecularCurve::Kind::kConstant;
  m.specular.constant = w;
  m.exponent = n;
  return m;
}
LightSample point(glm::dvec3 position, double intensity, double d0) {
  return LightSample{position, false, shade::Rgb(intensity), d0};
}

struct FrameStats {
  bool finite = true;
  bool non_negative = true;
  double min = 0, max = 0, mean = 0;
  size_t covered = 0;  // pixels with a surface (> 0 when the ambient term is on)
};

FrameStats stats(const Frame<float>& f) {
  FrameStats s;
  s.min = std::numeric_limits<double>::max();
  s.max = std::numeric_limits<double>::lowest();
  double sum = 0;
  for (float v : f.samples()) {
    s.finite = s.finite && std::isfinite(v);
    s.non_negative = s.non_negative && v >= 0.0f;
    s.min = std::min<double>(s.min, v);
    s.max = std::max<double>(s.max, v);
    sum += v;
    s.covered += v > 0.0f;
  }
  s.mean = sum / static_cast<double>(f.samples().size());
  return s;
}

// Fraction of pixels whose values differ by more than `tol`, and the mean |difference|.
struct Difference {
  double fraction_over = 0, mean_abs = 0;
};
Difference compare(const Frame<float>& a, const Frame<float>& b, double tol) {
  Difference d;
  size_t over = 0;
  double sum = 0;
  for (size_t i = 0; i < a.samples().size(); ++i) {
    const double e = std::abs(static_cast<double>(a.samples()[i]) - b.samples()[i]);
    over += e > tol;
    sum += e;
  }
  d.fraction_over = static_cast<double>(over) / a.samples().size();
  d.mean_abs = sum / a.samples().size();
  return d;
}

// The default scene with every length multiplied by s and I_p by s, so that
// I_p/(d + d0) and therefore the picture are the same at every scale.
Scene scaled_scene(double s) {
  Scene scene = shade::default_scene();
  scene.camera.eye *= s;
  scene.camera.target *= s;
  scene.camera.near_plane *= s;
  scene.camera.far_plane *= s;
  for (auto& l : scene.lights) {
    l.position *= s;
    l.d0 *= s;
    l.intensity *= s;
    l.radius *= s;
    l.edge_u *= s;
    l.edge_v *= s;
  }
  for (auto& sp : scene.spheres) {
    sp.center *= s;
    sp.radius *= s;
  }
  for (auto& p : scene.planes) {
    p.center *= s;
    p.half_size *= s;
  }
  return scene;
}

constexpr int kW = 96, kH = 72;  // small frames keep the suite fast under ASan

Outcome specular_exponent() {
  Checker c;
  const Material m = material(0.0, 1.0, 1.0);
  // Surface at the origin facing +y, light along (-1, 1, 0): the mirror direction R is
  // (1, 1, 0)/√2; the eye sits at angle φ from R, in the xy plane, at distance 3.
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}};
  const LightSample light = point({-std::sqrt(2.0), std::sqrt(2.0), 0}, 1.0, 1.0);
  const double attenuation = 1.0 / (2.0 + light.d0);
  double worst = 0;
  for (double n : {0.0, 0.5, 1.0, 10.0, 1e3, 1e5, 1e6}) {
    Material mn = m;
    mn.exponent = n;
    for (double phi : {0.0, 1e-6, 1e-4, 1e-3, 0.01, 0.1, 0.5, 0.785}) {
      const double a = std::numbers::pi / 4 - phi;  // angle of the eye above the +x axis
      const glm::dvec3 eye{3 * std::cos(a), 3 * std::sin(a), 0};
      const double s = shade::specular_term(mn, light, p, eye).r;
      // cosⁿφ without cancellation: cos φ = 1 - 2 sin²(φ/2).
      const double sh = std::sin(phi / 2);
      const double ref = attenuation * std::exp(n * std::log1p(-2 * sh * sh));
      c.require(std::isfinite(s), "n=" + fmt(n) + " φ=" + fmt(phi) + ": not finite");
      c.require(s >= 0 && s <= attenuation * (1 + 1e-12), "n=" + fmt(n) + ": outside [0, I_p/(d+d0)·w]");
      worst = std::max(worst, std::abs(s - ref));
    }
  }
  c.require(worst <= 1e-9, "largest |I_s - exp(n·log1p(-2sin²(φ/2)))| = " + fmt(worst));
  c.note("largest |error| " + fmt(worst) + " over n in 0..1e6, φ in 0..0.785 rad");
  for (double n : {0.0, 1e6}) {
    Scene scene = shade::default_scene();
    for (auto& mat : scene.materials) mat.exponent = n;
    const FrameStats st = stats(shade::render(scene, kW, kH));
    c.require(st.finite && st.non_negative, "rendered frame with n=" + fmt(n) + " has NaN/inf/negative");
  }
  c.note("frames at n = 0 and 1e6 finite");
  return c.outcome();
}

Outcome light_distance_to_zero() {
  Checker c;
  const Material m = material(0.8, 0.5, 10.0);
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}};
  double worst = 0;
  for (double d0 : {1.0, 1e-3, 1e-6, 1e-12, 1e-30, 0.0}) {
    for (double d : {1.0, 1e-3, 1e-6, 1e-12, 1e-30, 1e-300, 0.0}) {
      const LightSample light = point({0, d, 0}, 1.0, d0);
      const double diffuse = shade::diffuse_term(m, light, p).r;
      const double spec = shade::specular_term(m, light, p, {0, 5, 0}).r;
      c.require(std::isfinite(diffuse) && diffuse >= 0, "d=" + fmt(d) + " d0=" + fmt(d0) + ": diffuse " + fmt(diffuse));
      c.require(std::isfinite(spec) && spec >= 0, "d=" + fmt(d) + " d0=" + fmt(d0) + ": specular " + fmt(spec));
      if (d == 0.0) {
        // The light sits on the point: L has no direction, the sample adds nothing.
        c.require(diffuse == 0.0, "d = 0: diffuse " + fmt(diffuse));
        continue;
      }
      if (d + d0 < 1e-300) continue;  // below the documented floor of d + d0 (checked by the frame below)
      const double expected = 0.8 / (d + d0);
      worst = std::max(worst, std::abs(diffuse - expected) / expected);
    }
  }
  c.require(worst <= 1e-12, "relative error of k_d·I_p/(d+d0) = " + fmt(worst));
  c.note("k_d·I_p/(d+d0) exact to " + fmt(worst) + " relative for d from 1 to 1e-300, d0 from 1 to 0; "
         "d = 0 adds nothing");
  // The light touching the sphere's top with d0 = 0, at the largest I_p: intensities far
  // past the float range are stored as the largest float and counted, never inf or NaN.
  for (double d0 : {0.0, 1e-30}) {
    Scene scene = shade::default_scene();
    scene.lights = {shade::point_light(scene.spheres[0].center + glm::dvec3(0, scene.spheres[0].radius, 0),
                                       shade::kMaxIntensity, d0),
                    shade::point_light({1.2, 1e-300, 1.2}, shade::kMaxIntensity, d0)};  // on the floor
    for (auto& mat : scene.materials) mat.kd = shade::Rgb(shade::kMaxReflectivity);
    shade::RenderStats st;
    const Frame<float> f = shade::render(scene, kW, kH, {}, &st);
    const FrameStats fs = stats(f);
    c.require(fs.finite && fs.non_negative, "light on the surface, d0 = " + fmt(d0) + ": NaN/inf/negative");
    c.note("lights on the sphere and the floor, I_p = 1e30, k_d = 1e6, d0 = " + fmt(d0) + ": frame finite");
  }
  // 1500 such lights sum past the float range (≈ 3.4e38) on every lit pixel.
  Scene bright = shade::default_scene();
  bright.lights.assign(1500, shade::point_light(bright.lights[0].position, shade::kMaxIntensity, 0.0));
  for (auto& mat : bright.materials) mat.kd = shade::Rgb(shade::kMaxReflectivity);
  shade::RenderStats st;
  const FrameStats fs = stats(shade::render(bright, kW, kH, {}, &st));
  c.require(fs.finite && fs.non_negative, "1500 lights of 1e30: NaN/inf/negative");
  c.require(st.replaced_nonfinite > 0, "1500 lights of 1e30 did not pass the float range");
  c.note("1500 lights of 1e30 on k_d = 1e6: " + std::to_string(st.replaced_nonfinite) +
         " pixels past the float range stored as FLT_MAX, counted");
  return c.outcome();
}

Outcome light_intensity_range() {
  Checker c;
  Scene base = shade::default_scene();
  base.ambient = shade::Rgb(0.0);  // so that the frame is proportional to I_p
  const Frame<float> unit = shade::render(base, kW, kH);
  double worst = 0;
  for (double ip : {1e-30, 1e-20, 1e-10, 1.0, 1e10, 1e20, 1e29}) {  // 1e29·3.5: near the 1e30 limit
    Scene s = base;
    s.lights[0].intensity = ip * base.lights[0].intensity;
    const Frame<float> f = shade::render(s, kW, kH);
    const FrameStats st = stats(f);
    c.require(st.finite && st.non_negative, "I_p=" + fmt(ip) + ": NaN/inf/negative in the frame");
    for (size_t i = 0; i < f.samples().size(); ++i) {
      const double u = unit.samples()[i];
      if (u > 1e-3) worst = std::max(worst, std::abs(f.samples()[i] / ip - u) / u);
    }
  }
  c.require(worst <= 1e-6, "frame/I_p departs from the I_p = 1 frame by " + fmt(worst) + " relative");
  c.note("frame ∝ I_p to " + fmt(worst) + " relative for I_p in 1e-30..1e30");
  return c.outcome();
}

Outcome normal_dot_light() {
  Checker c;
  const Material m = material(1.0, 1.0, 5.0);
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}};
  const glm::dvec3 eye{0, 5, 5};
  double worst = 0;
  for (double deg : {0.0, 45.0, 89.0, 89.999999, 90.0, 90.000001, 135.0, 180.0}) {
    const double t = deg * std::numbers::pi / 180;
    const LightSample light = point({2 * std::sin(t), 2 * std::cos(t), 0}, 1.0, 0.0);
    const double diffuse = shade::diffuse_term(m, light, p).r;
    const double spec = shade::specular_term(m, light, p, eye).r;
    c.require(std::isfinite(diffuse) && std::isfinite(spec), fmt(deg) + "°: not finite");
    c.require(diffuse >= 0 && spec >= 0, fmt(deg) + "°: negative term");
    if (deg >= 90.0) {
      // cos 90° rounds to 6e-17 in double: the light is in the tangent plane, so the
      // term must be 0 or that rounding residue, never more.
      c.require(diffuse <= 1e-15, fmt(deg) + "°: diffuse " + fmt(diffuse) + " from behind/tangent");
      if (deg > 90.0) c.require(spec == 0.0, fmt(deg) + "°: specular from behind");
    } else {
      worst = std::max(worst, std::abs(diffuse - 0.5 * std::cos(t)));
    }
  }
  c.require(worst <= 1e-15, "Lambert error " + fmt(worst));
  c.note("Lambert exact to " + fmt(worst) + "; 0 at 90° and beyond, specular 0 behind");
  // Grazing and back-facing views of the floor plane.
  for (double eye_y : {1e-9, 0.0, -1.0}) {
    Scene s = shade::default_scene();
    s.camera.eye.y = eye_y;
    s.camera.target = {0, eye_y == -1.0 ? 0.5 : eye_y, 0};
    const FrameStats st = stats(shade::render(s, kW, kH));
    c.require(st.finite && st.non_negative, "eye at y=" + fmt(eye_y) + ": NaN/inf/negative");
  }
  Scene s = shade::default_scene();
  s.lights[0].position.y = 0.0;  // the light in the floor's plane: N·L = 0 on the floor
  const FrameStats st = stats(shade::render(s, kW, kH));
  c.require(st.finite && st.non_negative, "light in the floor plane: NaN/inf/negative");
  c.note("grazing (eye 1e-9 and 0 above the floor), back-facing and in-plane light frames finite");
  return c.outcome();
}

Outcome degenerate_geometry() {
  Checker c;
  const Scene scene = shade::default_scene();
  const glm::dmat4 vp = shade::view_projection(scene.camera, kW, kH);
  auto draw = [&](const shade::Mesh& mesh) {
    const shade::Geometry g = shade::geometry_of({mesh});
    std::vector<uint32_t> tris(g.triangle_count());
    for (uint32_t i = 0; i < tris.size(); ++i) tris[i] = i;
    shade::RasterJob job;
    job.geometry = &g;
    job.triangles = &tris;
    job.view_projection = vp;
    shade::VisibilityBuffer vb;
    vb.reset(kW, kH);
    shade::rasterize(job, vb);
    size_t drawn = 0;
    bool finite = true;
    for (size_t i = 0; i < vb.triangle.size(); ++i) {
      if (vb.triangle[i] == shade::kNoTriangle) continue;
      ++drawn;
      finite = finite && std::isfinite(vb.depth[i]) && std::isfinite(vb.b1[i]) && std::isfinite(vb.b2[i]);
    }
    return std::pair{drawn, finite};
  };
  const glm::dvec3 a{0, 1, 0}, b{1, 1, 0}, up{0, 1, 0}, zero{0, 0, 0};
  const shade::Mesh point_mesh{{a, a, a}, {up, up, up}, {0, 1, 2}, 0, false};
  const shade::Mesh line{{a, b, 0.5 * (a + b)}, {up, up, up}, {0, 1, 2}, 0, false};
  const shade::Mesh sliver{{a, b, a + glm::dvec3(0, 1e-20, 0)}, {up, up, up}, {0, 1, 2}, 0, false};
  const shade::Mesh at_eye{{scene.camera.eye, b, a + glm::dvec3(0, 1, 0)}, {up, up, up}, {0, 1, 2}, 0, false};
  for (const auto& [name, mesh, may_draw] :
       {std::tuple{"three equal vertices", point_mesh, false}, std::tuple{"collinear vertices", line, false},
        std::tuple{"1e-20 sliver", sliver, false}, std::tuple{"vertex at the eye", at_eye, true}}) {
    const auto [drawn, finite] = draw(mesh);
    c.require(finite, std::string(name) + ": NaN/inf in the visibility buffer");
    if (!may_draw) c.require(drawn <= 1, std::string(name) + ": drew " + std::to_string(drawn) + " pixels");
  }
  // A zero normal reaching the lighting gives no directional light, not NaN.
  const SurfacePoint p{{0, 0, 0}, zero};
  const Material m = material(0.8, 0.5, 10);
  c.require(std::isfinite(shade::intensity(m, {point({0, 2, 0}, 1.0, 1.0)}, shade::Rgb(0.1), p, {0, 3, 3}).r),
            "zero normal: not finite");
  // Through the whole renderer: an OBJ file whose faces are degenerate and whose normals
  // are zero vectors, next to a good triangle.
  const std::string obj = std::filesystem::temp_directory_path() /
                          ("phosphor-stability-" + std::to_string(getpid()) + ".obj");
  std::ofstream(obj) << "v -1 0.2 0\nv 1 0.2 0\nv 0 1.5 0\nv 2 0.2 0\nvn 0 0 0\n"
                        "f 1//1 2//1 3//1\nf 3//1 3//1 3//1\nf 1//1 2//1 4//1\n";
  Scene with_obj = shade::default_scene();
  with_obj.meshes.push_back(shade::MeshObject{obj, glm::dvec3(0, 0, 1), 1.0, 0});
  const FrameStats st = stats(shade::render(with_obj, kW, kH));
  std::filesystem::remove(obj);
  c.require(st.finite && st.non_negative, "OBJ with degenerate faces and zero normals: NaN/inf/negative");
  for (double tiny : {1e-300, 1e-150, 1e-30}) {
    Scene s = shade::default_scene();
    s.spheres[0].radius = tiny;
    s.planes[0].half_size = tiny;
    const FrameStats ts = stats(shade::render(s, kW, kH));
    c.require(ts.finite && ts.non_negative, "sphere radius / plane size " + fmt(tiny) + ": NaN/inf/negative");
  }
  c.note("zero-area triangles draw at most 1 px, visibility buffer finite; zero normals shade finite; "
         "an OBJ with degenerate faces and zero normals and objects of size 1e-300 render finite");
  return c.outcome();
}

Outcome non_finite_scene_values() {
  Checker c;
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  using Setter = std::function<void(Scene&, double)>;
  const std::vector<std::pair<std::string, Setter>> fields = {
      {"$.camera.eye", [](Scene& s, double v) { s.camera.eye.x = v; }},
      {"$.camera.target", [](Scene& s, double v) { s.camera.target.y = v; }},
      {"$.camera.up", [](Scene& s, double v) { s.camera.up.z = v; }},
      {"$.camera.fov_y_degrees", [](Scene& s, double v) { s.camera.fov_y_degrees = v; }},
      {"$.camera.near", [](Scene& s, double v) { s.camera.near_plane = v; }},
      {"$.camera.far", [](Scene& s, double v) { s.camera.far_plane = v; }},
      {"$.ambient", [](Scene& s, double v) { s.ambient.g = v; }},
      {"$.materials[1].kd", [](Scene& s, double v) { s.materials[1].kd.r = v; }},
      {"$.materials[1].specular", [](Scene& s, double v) { s.materials[1].specular.constant = v; }},
      {"$.materials[1].exponent", [](Scene& s, double v) { s.materials[1].exponent = v; }},
      {"$.lights[0].position", [](Scene& s, double v) { s.lights[0].position.z = v; }},
      {"$.lights[0].intensity", [](Scene& s, double v) { s.lights[0].intensity.b = v; }},
      {"$.lights[0].d0", [](Scene& s, double v) { s.lights[0].d0 = v; }},
      {"$.spheres[0].center", [](Scene& s, double v) { s.spheres[0].center.x = v; }},
      {"$.spheres[0].radius", [](Scene& s, double v) { s.spheres[0].radius = v; }},
      {"$.planes[0].center", [](Scene& s, double v) { s.planes[0].center.y = v; }},
      {"$.planes[0].normal", [](Scene& s, double v) { s.planes[0].normal.y = v; }},
      {"$.planes[0].half_size", [](Scene& s, double v) { s.planes[0].half_size = v; }},
  };
  size_t refused = 0;
  for (const auto& [path, set] : fields) {
    for (double v : bad_values) {
      Scene s = shade::default_scene();
      set(s, v);
      try {
        shade::render(s, 8, 6);
        c.require(false, path + " = " + fmt(v) + " was rendered");
      } catch (const Error& e) {
        const std::string what = e.what();
        // $.camera errors for near/far name the camera block.
        const std::string want = path.rfind("$.camera.n", 0) == 0 || path.rfind("$.camera.f", 0) == 0
                                     ? path.substr(0, path.rfind('.'))
                                     : path;
        c.require(what.find(want) != std::string::npos, path + ": error does not name it: " + what);
        ++refused;
      }
    }
  }
  // JSON has no NaN literal; a number past the double range is its infinity.
  for (const char* json : {R"({"ambient": 1e999})", R"({"lights": [{"intensity": -1e999}]})",
                           R"({"ambient": NaN})", R"({"ambient": Infinity})"}) {
    try {
      shade::parse_scene(json, "stiff.json");
      c.require(false, std::string(json) + " was accepted");
    } catch (const Error& e) {
      c.require(std::string(e.what()).find("stiff.json") != std::string::npos, "error lacks the file name");
      ++refused;
    }
  }
  c.note(std::to_string(refused) + " NaN/±inf values in " + std::to_string(fields.size()) +
         " fields and 4 JSON spellings refused, each naming its field");
  return c.outcome();
}

Outcome scene_scales() {
  Checker c;
  const Frame<float> ref = shade::render(scaled_scene(1.0), kW, kH);
  double worst_fraction = 0, worst_mean = 0;
  for (double s : {1e-6, 1e-3, 1e3, 1e6}) {
    const Frame<float> f = shade::render(scaled_scene(s), kW, kH);
    const FrameStats st = stats(f);
    c.require(st.finite && st.non_negative, "scale " + fmt(s) + ": NaN/inf/negative");
    const Difference d = compare(f, ref, 1e-3);
    worst_fraction = std::max(worst_fraction, d.fraction_over);
    worst_mean = std::max(worst_mean, d.mean_abs);
  }
  c.require(worst_fraction <= 0.005, "pixels off by > 1e-3: " + fmt(100 * worst_fraction) + "%");
  c.require(worst_mean <= 1e-4, "mean |difference| " + fmt(worst_mean));
  c.note("largest share of pixels off by > 1e-3: " + fmt(100 * worst_fraction) + "%, mean |Δ| " +
         fmt(worst_mean) + " against scale 1");
  return c.outcome();
}

Outcome clip_planes() {
  Checker c;
  const Frame<float> ref = shade::render(shade::default_scene(), kW, kH);
  double worst_fraction = 0;
  for (double near : {1e-6, 1e-3, 1.0}) {
    for (double far : {20.0, 1e3, 1e6}) {
      Scene s = shade::default_scene();
      s.camera.near_plane = near;
      s.camera.far_plane = far;
      const Frame<float> f = shade::render(s, kW, kH);
      const FrameStats st = stats(f);
      c.require(st.finite && st.non_negative, "near " + fmt(near) + " far " + fmt(far) + ": NaN/inf");
      worst_fraction = std::max(worst_fraction, compare(f, ref, 1e-3).fraction_over);
    }
  }
  c.require(worst_fraction <= 0.01, "pixels changed by > 1e-3: " + fmt(100 * worst_fraction) + "%");
  c.note("largest share of pixels changed: " + fmt(100 * worst_fraction) + "% (far/near up to 1e12)");
  return c.outcome();
}

}  // namespace

std::vector<Case> shading_cases() {
  return {
      {"SpecularExponent0To1e6", "specular exponent n from 0 to 10⁶",
       "finite, 0 ≤ I_s ≤ I_p/(d+d0)·w, |I_s − I_p/(d+d0)·w·exp(n·log1p(−2sin²(φ/2)))| ≤ 1e-9; frames finite",
       specular_exponent},
      {"LightDistanceToZero", "d → 0 with d0 → 0",
       "k_d·I_p/(d+d0) finite and exact to 1e-12 relative for d down to 1e-300 and d0 down to 0; lights on the surfaces with d0 = 0 at I_p = 1e30, k_d = 1e6: frame finite (values past the float range stored as FLT_MAX and counted)",
       light_distance_to_zero},
      {"LightIntensity1em30To1e30", "I_p from 10⁻³⁰ to 10³⁰",
       "frame finite and proportional to I_p within 1e-6 relative (1e-30 to 3.5e29, under the 1e30 limit)", light_intensity_range},
      {"NormalDotLight", "N·L at 0, grazing and back-facing",
       "diffuse = k_d·I_p/(d+d0)·cos θ (≤ 1e-15 abs), 0 at/after 90°, no specular from behind; grazing and back-facing frames finite",
       normal_dot_light},
      {"DegenerateTrianglesZeroNormals", "degenerate triangles and zero-length normals",
       "zero-area triangles draw ≤ 1 px; visibility buffer, shading and frames (OBJ with degenerate faces, zero normals) finite", degenerate_geometry},
      {"NanInfInSceneValues", "NaN and infinity in scene values",
       "clear error naming the field (JSON path), for every numeric field", non_finite_scene_values},
      {"SceneScale1em6To1e6", "scene scales from 10⁻⁶ to 10⁶",
       "finite; ≤ 0.5% of pixels differ by > 1e-3 from scale 1 (lengths, d0 and I_p scaled together)",
       scene_scales},
      {"ExtremeNearFar", "extreme near/far planes",
       "finite; ≤ 1% of pixels change by > 1e-3 for near 1e-6..1, far 20..1e6", clip_planes},
  };
}

}  // namespace phosphor::stability
