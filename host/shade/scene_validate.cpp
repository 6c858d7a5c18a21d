#include "host/shade/scene_validate.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "driver/error.h"

namespace phosphor::shade {

namespace {
[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw Error(ErrorCode::kInvalidInput, "scene " + path + ": " + what);
}
void finite(const std::string& path, double v) {
  if (!std::isfinite(v)) bad(path, "must be a finite number");
}
void in_range(const std::string& path, double v, double lo, double hi) {
  finite(path, v);
  if (v < lo || v > hi) {
    bad(path, "is " + std::to_string(v) + "; use a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}
void position(const std::string& path, const glm::dvec3& v) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) bad(path + "[" + std::to_string(i) + "]", "must be a finite number");
    if (std::abs(v[i]) > kMaxCoordinate) {
      bad(path + "[" + std::to_string(i) + "]", "is beyond ±1e12; scale the scene down");
    }
  }
}
void direction(const std::string& path, const glm::dvec3& v) {
  position(path, v);
  const double l = glm::length(v);
  if (!(l > 1e-150)) bad(path, "must not be the zero vector; give a direction such as [0, -1, 0]");
}
void colour(const std::string& path, const Rgb& c, double hi) {
  for (int i = 0; i < 3; ++i) in_range(path + (c.r == c.g && c.g == c.b ? "" : "[" + std::to_string(i) + "]"), c[i], 0.0, hi);
}
void count(const std::string& path, long long v, long long lo, long long hi) {
  if (v < lo || v > hi) {
    bad(path, "is " + std::to_string(v) + "; use a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

void mapping(const std::string& p, const Mapping& m) {
  position(p + ".origin", m.origin);
  direction(p + ".axis", m.axis);
  position(p + ".reference", m.reference);
  for (int i = 0; i < 2; ++i) {
    const std::string idx = "[" + std::to_string(i) + "]";
    in_range(p + ".scale" + idx, m.scale[i], 1e-12, kMaxCoordinate);
    in_range(p + ".repeat" + idx, m.repeat[i], 1e-6, 1e6);
    in_range(p + ".offset" + idx, m.offset[i], -1e6, 1e6);
  }
}
}  // namespace

void validate_camera(const Camera& c) {
  position("$.camera.eye", c.eye);
  position("$.camera.target", c.target);
  direction("$.camera.up", c.up);
  const glm::dvec3 view = c.target - c.eye;
  if (!(glm::length(view) > 0.0)) bad("$.camera.target", "must differ from the eye");
  if (!(glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) > 1e-9)) {
    bad("$.camera.up", "must not be parallel to the viewing direction");
  }
  in_range("$.camera.fov_y_degrees", c.fov_y_degrees, 1e-3, 179.0);
  finite("$.camera.near", c.near_plane);
  finite("$.camera.far", c.far_plane);
  if (!(c.near_plane > 0 && c.far_plane > c.near_plane)) bad("$.camera", "needs 0 < near < far");
  if (c.far_plane / c.near_plane > 1e12) bad("$.camera.far", "far/near exceeds 1e12; raise near or lower far");
}

void validate(const Scene& s) {
  validate_camera(s.camera);
  colour("$.ambient", s.ambient, kMaxIntensity);
  if (s.materials.empty()) bad("$.materials", "needs at least one material");
  size_t texels = 0;
  for (size_t i = 0; i < s.textures.size(); ++i) {
    const Texture& t = s.textures[i];
    const std::string p = "$.textures[" + std::to_string(i) + "]";
    count(p + ".width", t.width, 1, kMaxTextureSide);
    count(p + ".height", t.height, 1, kMaxTextureSide);
    if (t.channels != 1 && t.channels != 3) bad(p + ".channels", "must be 1 (grey) or 3 (r, g, b)");
    texels += static_cast<size_t>(t.width) * t.height * t.channels;
    if (texels > kMaxTextureTexels) bad(p, "textures hold more than 64 Mi values together; use smaller patterns");
    if (t.texels.size() != static_cast<size_t>(t.width) * t.height * t.channels) {
      bad(p + ".data", "holds " + std::to_string(t.texels.size()) + " values; width·height·channels = " +
                           std::to_string(static_cast<size_t>(t.width) * t.height * t.channels));
    }
    for (size_t k = 0; k < t.texels.size(); ++k) {
      if (!std::isfinite(t.texels[k]) || t.texels[k] < 0 || t.texels[k] > kMaxReflectivity) {
        bad(p + ".data[" + std::to_string(k) + "]", "must be a finite number in [0, 1e6]");
      }
    }
  }
  for (size_t i = 0; i < s.materials.size(); ++i) {
    const Material& m = s.materials[i];
    const std::string p = "$.materials[" + std::to_string(i) + "]";
    colour(p + ".kd", m.kd, kMaxReflectivity);
    const SpecularCurve& w = m.specular;
    switch (w.kind) {
      case SpecularCurve::Kind::kConstant:
        in_range(p + ".specular", w.constant, 0.0, kMaxReflectivity);
        break;
      case SpecularCurve::Kind::kFresnel:
        in_range(p + ".specular.ior", w.ior, 1.0, 10.0);
        in_range(p + ".specular.scale", w.scale, 0.0, kMaxReflectivity);
        break;
      case SpecularCurve::Kind::kTable: {
        if (w.table.size() < 2 || w.table.size() > 1024) {
          bad(p + ".specular.table", "needs 2 to 1024 [theta_degrees, w] pairs");
        }
        for (size_t k = 0; k < w.table.size(); ++k) {
          const std::string q = p + ".specular.table[" + std::to_string(k) + "]";
          in_range(q + "[0]", w.table[k].first, 0.0, 90.0);
          in_range(q + "[1]", w.table[k].second, 0.0, kMaxReflectivity);
          if (k > 0 && !(w.table[k].first > w.table[k - 1].first)) {
            bad(q + "[0]", "angles must increase strictly along the table");
          }
        }
        break;
      }
    }
    in_range(p + ".exponent", m.exponent, 0.0, kMaxExponent);
    auto tex = [&](const std::string& key, const TextureRef& r, bool grey_only) {
      if (!r.used()) return;
      if (r.texture >= static_cast<int>(s.textures.size())) {
        bad(p + "." + key + ".texture", "index " + std::to_string(r.texture) + " names no texture (there are " +
                                            std::to_string(s.textures.size()) + "); define it under $.textures");
      }
      if (grey_only && s.textures[r.texture].channels != 1) bad(p + "." + key + ".texture", "must be a grey (1-channel) texture");
      mapping(p + "." + key + ".mapping", r.mapping);
    };
    tex("pattern", m.pattern, false);
    tex("reflectivity", m.reflectivity, true);
    tex("bump", m.bump, true);
    in_range(p + ".bump.height", m.bump_height, -kMaxCoordinate, kMaxCoordinate);
    in_range(p + ".transparency.r", m.r, 0.0, 1.0);
    in_range(p + ".transparency.refraction_shift", m.refraction_shift, -1.0, 1.0);
  }
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    const std::string p = "$.lights[" + std::to_string(i) + "]";
    colour(p + ".intensity", l.intensity, kMaxIntensity);
    in_range(p + ".d0", l.d0, 0.0, kMaxIntensity);
    if (l.kind == Light::Kind::kDirectional) {
      direction(p + ".direction", l.direction);
    } else {
      position(p + ".position", l.position);
    }
    if (l.kind == Light::Kind::kRectangle) {
      position(p + ".edge_u", l.edge_u);
      position(p + ".edge_v", l.edge_v);
      if (!(glm::length(glm::cross(l.edge_u, l.edge_v)) > 0)) bad(p + ".edge_v", "edges must span a rectangle (not parallel, not zero)");
    }
    if (l.kind == Light::Kind::kDisc) direction(p + ".direction", l.direction);
    if (l.kind == Light::Kind::kDisc || l.kind == Light::Kind::kSphere) in_range(p + ".radius", l.radius, 0.0, kMaxCoordinate);
    if (l.distributed()) count(p + ".samples", l.samples, 1, kMaxLightSamples);
    count(p + ".shadow_map_size", l.shadow_map_size, 16, kMaxShadowMapSize);
    in_range(p + ".shadow_bias", l.shadow_bias, 0.0, 100.0);
    count(p + ".pattern_size", l.pattern_size, 4, kMaxPatternSize);
    if (l.shadow == ShadowKind::kMap && l.distributed()) {
      bad(p + ".shadow", "\"map\" needs a point or directional light (one map per sample point would be needed); "
                         "use \"polyhedra\" or \"pattern\" for distributed lights");
    }
  }
  auto material_ok = [&](const std::string& p, int m) {
    if (m < 0 || m >= static_cast<int>(s.materials.size())) {
      bad(p + ".material", "index " + std::to_string(m) + " names no material (there are " +
                               std::to_string(s.materials.size()) + ")");
    }
  };
  for (size_t i = 0; i < s.spheres.size(); ++i) {
    const std::string p = "$.spheres[" + std::to_string(i) + "]";
    position(p + ".center", s.spheres[i].center);
    in_range(p + ".radius", s.spheres[i].radius, 1e-300, kMaxCoordinate);
    if (!(s.spheres[i].radius > 0)) bad(p + ".radius", "must be > 0");
    count(p + ".triangles", s.spheres[i].triangles, 0, kMaxSphereTriangles);
    material_ok(p, s.spheres[i].material);
  }
  for (size_t i = 0; i < s.planes.size(); ++i) {
    const std::string p = "$.planes[" + std::to_string(i) + "]";
    position(p + ".center", s.planes[i].center);
    direction(p + ".normal", s.planes[i].normal);
    in_range(p + ".half_size", s.planes[i].half_size, 0.0, kMaxCoordinate);
    if (!(s.planes[i].half_size > 0)) bad(p + ".half_size", "must be > 0");
    material_ok(p, s.planes[i].material);
  }
  for (size_t i = 0; i < s.boxes.size(); ++i) {
    const std::string p = "$.boxes[" + std::to_string(i) + "]";
    position(p + ".min", s.boxes[i].min);
    position(p + ".max", s.boxes[i].max);
    for (int k = 0; k < 3; ++k) {
      if (!(s.boxes[i].max[k] > s.boxes[i].min[k])) bad(p + ".max", "every component must exceed min's");
    }
    material_ok(p, s.boxes[i].material);
  }
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    const std::string p = "$.meshes[" + std::to_string(i) + "]";
    if (s.meshes[i].path.empty()) bad(p + ".obj", "needs the path of a Wavefront OBJ file");
    position(p + ".translate", s.meshes[i].translate);
    in_range(p + ".scale", std::abs(s.meshes[i].scale), 1e-12, kMaxCoordinate);
    material_ok(p, s.meshes[i].material);
  }
}

}  // namespace phosphor::shade
