#include "host/shade/scene_json.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "driver/error.h"
#include "host/shade/scene_validate.h"
#include "host/shade/texture.h"
#include "io/json_reader.h"

namespace phosphor::shade {

namespace {
using nlohmann::json;

// The scene's own value shapes (vectors, colours, textures, ...) on top of the shared reader.
struct Reader : JsonReader {
  using JsonReader::JsonReader;
  using JsonReader::opt;

  glm::dvec3 vec3(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) bad(path, "expected an array of 3 numbers, e.g. [0, 1, 0]");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
  }
  glm::dvec2 vec2(const json& j, const std::string& path) const {
    if (j.is_number()) return glm::dvec2(number(j, path));
    if (!j.is_array() || j.size() != 2) bad(path, "expected a number or an array of 2 numbers, e.g. [1, 1]");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]")};
  }
  // A grey value (one number) or an [r, g, b] colour.
  Rgb colour(const json& j, const std::string& path) const {
    if (j.is_number()) return Rgb{number(j, path)};
    if (!j.is_array() || j.size() != 3) bad(path, "expected a number (grey) or [r, g, b]");
    return vec3(j, path);
  }

  void opt(const json& j, const char* key, const std::string& path, glm::dvec3& out) const {
    if (j.contains(key)) out = vec3(j[key], path + "." + key);
  }
  void opt(const json& j, const char* key, const std::string& path, glm::dvec2& out) const {
    if (j.contains(key)) out = vec2(j[key], path + "." + key);
  }
  void opt_colour(const json& j, const char* key, const std::string& path, Rgb& out) const {
    if (j.contains(key)) out = colour(j[key], path + "." + key);
  }

  template <typename T>
  int by_name_or_index(const json& j, const std::string& p, const std::vector<T>& list, const char* what,
                       const char* where) const {
    if (j.is_number_integer()) {
      const int i = integer(j, p);
      if (i < 0 || i >= static_cast<int>(list.size())) {
        bad(p, "index " + std::to_string(i) + " names no " + what + " (there are " + std::to_string(list.size()) + ")");
      }
      return i;
    }
    if (j.is_string()) {
      for (size_t i = 0; i < list.size(); ++i) {
        if (list[i].name == j.get<std::string>()) return static_cast<int>(i);
      }
      bad(p, std::string("no ") + what + " named '" + j.get<std::string>() + "'; define it under " + where);
    }
    bad(p, std::string("expected a ") + what + " name or index");
  }

  void opt_material(const json& j, const std::string& path, const Scene& s, int& out) const {
    if (j.contains("material")) out = by_name_or_index(j["material"], path + ".material", s.materials, "material", "$.materials");
  }

  const json& array(const json& j, const char* key, const std::string& path, size_t limit = kMaxSceneObjects) const {
    return JsonReader::array(j, key, path, limit);
  }

  Mapping mapping(const json& j, const std::string& p) const {
    check_keys(j, p, {"type", "origin", "axis", "reference", "scale", "repeat", "offset"});
    Mapping m;
    if (j.contains("type")) {
      const std::string t = string(j["type"], p + ".type");
      if (t == "planar") m.kind = Mapping::Kind::kPlanar;
      else if (t == "spherical") m.kind = Mapping::Kind::kSpherical;
      else if (t == "cylindrical") m.kind = Mapping::Kind::kCylindrical;
      else bad(p + ".type", "unknown mapping '" + t + "'; use \"planar\", \"spherical\" or \"cylindrical\"");
    }
    opt(j, "origin", p, m.origin);
    opt(j, "axis", p, m.axis);
    opt(j, "reference", p, m.reference);
    opt(j, "scale", p, m.scale);
    opt(j, "repeat", p, m.repeat);
    opt(j, "offset", p, m.offset);
    return m;
  }

  TextureRef texture_ref(const json& j, const std::string& p, const Scene& s, double* height) const {
    if (height) check_keys(j, p, {"texture", "mapping", "height"});
    else check_keys(j, p, {"texture", "mapping"});
    TextureRef r;
    if (!j.contains("texture")) bad(p + ".texture", "required: the name or index of a texture in $.textures");
    r.texture = by_name_or_index(j["texture"], p + ".texture", s.textures, "texture", "$.textures");
    if (j.contains("mapping")) r.mapping = mapping(j["mapping"], p + ".mapping");
    if (height) opt(j, "height", p, *height);
    return r;
  }

  Texture texture(const json& j, const std::string& p, size_t& budget) const {
    check_keys(j, p, {"name", "width", "height", "channels", "data", "checker", "noise"});
    Texture t;
    if (j.contains("name")) t.name = string(j["name"], p + ".name");
    auto side = [&](const json& v, const std::string& q) {
      const int n = integer(v, q);
      if (n < 1 || n > kMaxTextureSide) bad(q, "use a size in [1, " + std::to_string(kMaxTextureSide) + "]");
      return n;
    };
    auto spend = [&](size_t n) {
      if (n > budget) bad(p, "textures hold more than 64 Mi values together; use smaller patterns");
      budget -= n;
    };
    const int kinds = j.contains("data") + j.contains("checker") + j.contains("noise");
    if (kinds != 1) bad(p, "give exactly one of \"data\" (a pattern array), \"checker\" or \"noise\"");
    if (j.contains("checker")) {
      const json& c = j["checker"];
      check_keys(c, p + ".checker", {"size", "squares", "low", "high"});
      const int size = c.contains("size") ? side(c["size"], p + ".checker.size") : 64;
      int squares = 8;
      double low = 0.2, high = 1.0;
      opt(c, "squares", p + ".checker", squares);
      if (squares < 1 || squares > size) bad(p + ".checker.squares", "use 1 to size squares");
      opt(c, "low", p + ".checker", low);
      opt(c, "high", p + ".checker", high);
      spend(static_cast<size_t>(size) * size);
      Texture g = checker_texture(t.name, size, squares, static_cast<float>(low), static_cast<float>(high));
      return g;
    }
    if (j.contains("noise")) {
      const json& c = j["noise"];
      check_keys(c, p + ".noise", {"size", "cells", "seed"});
      const int size = c.contains("size") ? side(c["size"], p + ".noise.size") : 128;
      int cells = 8, seed = 1;
      opt(c, "cells", p + ".noise", cells);
      if (cells < 1 || cells > size) bad(p + ".noise.cells", "use 1 to size cells");
      opt(c, "seed", p + ".noise", seed);
      spend(static_cast<size_t>(size) * size);
      return noise_texture(t.name, size, cells, static_cast<uint32_t>(seed));
    }
    if (!j.contains("width") || !j.contains("height")) bad(p, "a pattern array needs \"width\" and \"height\"");
    t.width = side(j["width"], p + ".width");
    t.height = side(j["height"], p + ".height");
    if (j.contains("channels")) t.channels = integer(j["channels"], p + ".channels");
    if (t.channels != 1 && t.channels != 3) bad(p + ".channels", "must be 1 (grey) or 3 (r, g, b)");
    const size_t n = static_cast<size_t>(t.width) * t.height * t.channels;
    spend(n);
    const json& d = j["data"];
    if (!d.is_array() || d.size() != n) {
      bad(p + ".data", "expected an array of width·height·channels = " + std::to_string(n) + " numbers, rows from the top");
    }
    t.texels.resize(n);
    for (size_t i = 0; i < n; ++i) t.texels[i] = static_cast<float>(number(d[i], p + ".data[" + std::to_string(i) + "]"));
    return t;
  }

  Material material(const json& j, const std::string& p, size_t i, const Scene& s) const {
    check_keys(j, p, {"name", "kd", "specular", "exponent", "pattern", "reflectivity", "bump", "transparency"});
    Material m;
    m.name = "material" + std::to_string(i);
    if (j.contains("name")) m.name = string(j["name"], p + ".name");
    opt_colour(j, "kd", p, m.kd);
    if (j.contains("specular")) {
      const json& w = j["specular"];
      const std::string q = p + ".specular";
      if (w.is_number()) {
        m.specular.constant = number(w, q);
      } else {
        check_keys(w, q, {"table", "fresnel"});
        if (w.contains("table") == w.contains("fresnel")) bad(q, "give either \"table\" or \"fresnel\"");
        if (w.contains("table")) {
          m.specular.kind = SpecularCurve::Kind::kTable;
          const json& t = array(w, "table", q, 1024);
          for (size_t k = 0; k < t.size(); ++k) {
            const std::string e = q + ".table[" + std::to_string(k) + "]";
            if (!t[k].is_array() || t[k].size() != 2) bad(e, "expected [theta_degrees, w]");
            m.specular.table.push_back({number(t[k][0], e + "[0]"), number(t[k][1], e + "[1]")});
          }
        } else {
          m.specular.kind = SpecularCurve::Kind::kFresnel;
          const json& f = w["fresnel"];
          check_keys(f, q + ".fresnel", {"ior", "scale"});
          opt(f, "ior", q + ".fresnel", m.specular.ior);
          opt(f, "scale", q + ".fresnel", m.specular.scale);
        }
      }
    }
    opt(j, "exponent", p, m.exponent);
    if (j.contains("pattern")) m.pattern = texture_ref(j["pattern"], p + ".pattern", s, nullptr);
    if (j.contains("reflectivity")) m.reflectivity = texture_ref(j["reflectivity"], p + ".reflectivity", s, nullptr);
    if (j.contains("bump")) {
      m.bump_height = 0.01;
      m.bump = texture_ref(j["bump"], p + ".bump", s, &m.bump_height);
    }
    if (j.contains("transparency")) {
      const json& t = j["transparency"];
      check_keys(t, p + ".transparency", {"r", "refraction_shift"});
      m.transparent = true;
      m.r = 0.5;
      opt(t, "r", p + ".transparency", m.r);
      opt(t, "refraction_shift", p + ".transparency", m.refraction_shift);
    }
    return m;
  }

  void light(const json& j, const std::string& p, Scene& s) const {
    check_keys(j, p, {"type", "position", "direction", "edge_u", "edge_v", "radius", "intensity", "d0", "samples",
                      "sampling", "shadow", "shadow_map_size", "shadow_bias", "pattern_size"});
    Light l;
    const std::string type = j.contains("type") ? string(j["type"], p + ".type") : "point";
    using K = Light::Kind;
    if (type == "ambient") {
      check_keys(j, p, {"type", "intensity"});
      Rgb add{0.0};
      opt_colour(j, "intensity", p, add);
      s.ambient += add;
      return;
    }
    if (type == "point") l.kind = K::kPoint;
    else if (type == "directional") l.kind = K::kDirectional;
    else if (type == "rectangle") l.kind = K::kRectangle;
    else if (type == "disc") l.kind = K::kDisc;
    else if (type == "sphere") l.kind = K::kSphere;
    else bad(p + ".type", "unknown light type '" + type + "'; use point, directional, rectangle, disc, sphere or ambient");
    opt(j, "position", p, l.position);
    opt(j, "direction", p, l.direction);
    opt(j, "edge_u", p, l.edge_u);
    opt(j, "edge_v", p, l.edge_v);
    opt(j, "radius", p, l.radius);
    opt_colour(j, "intensity", p, l.intensity);
    opt(j, "d0", p, l.d0);
    opt(j, "samples", p, l.samples);
    if (j.contains("sampling")) {
      const std::string m = string(j["sampling"], p + ".sampling");
      if (m == "stratified") l.sampling = Sampling::kStratified;
      else if (m == "hammersley") l.sampling = Sampling::kHammersley;
      else bad(p + ".sampling", "unknown sampling '" + m + "'; use \"stratified\" or \"hammersley\"");
    }
    if (j.contains("shadow")) {
      const std::string m = string(j["shadow"], p + ".shadow");
      if (m == "none") l.shadow = ShadowKind::kNone;
      else if (m == "map") l.shadow = ShadowKind::kMap;
      else if (m == "polyhedra") l.shadow = ShadowKind::kPolyhedra;
      else if (m == "pattern") l.shadow = ShadowKind::kPattern;
      else bad(p + ".shadow", "unknown shadow kind '" + m + "'; use none, map, polyhedra or pattern");
    }
    opt(j, "shadow_map_size", p, l.shadow_map_size);
    opt(j, "shadow_bias", p, l.shadow_bias);
    opt(j, "pattern_size", p, l.pattern_size);
    s.lights.push_back(l);
  }
};
}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  Reader r(source);
  const json root = r.parse(text);
  r.check_keys(root, "$", {"camera", "ambient", "textures", "materials", "lights", "spheres", "planes", "boxes", "meshes"});
  Scene s;
  s.lights.clear();
  if (root.contains("camera")) {
    const json& c = root["camera"];
    r.check_keys(c, "$.camera", {"eye", "target", "up", "fov_y_degrees", "near", "far"});
    r.opt(c, "eye", "$.camera", s.camera.eye);
    r.opt(c, "target", "$.camera", s.camera.target);
    r.opt(c, "up", "$.camera", s.camera.up);
    r.opt(c, "fov_y_degrees", "$.camera", s.camera.fov_y_degrees);
    r.opt(c, "near", "$.camera", s.camera.near_plane);
    r.opt(c, "far", "$.camera", s.camera.far_plane);
  }
  r.opt_colour(root, "ambient", "$", s.ambient);
  if (root.contains("textures")) {
    const json& a = r.array(root, "textures", "$", 1024);
    size_t budget = kMaxTextureTexels;
    for (size_t i = 0; i < a.size(); ++i) s.textures.push_back(r.texture(a[i], "$.textures[" + std::to_string(i) + "]", budget));
  }
  if (root.contains("materials")) {
    s.materials.clear();
    const json& a = r.array(root, "materials", "$");
    for (size_t i = 0; i < a.size(); ++i) s.materials.push_back(r.material(a[i], "$.materials[" + std::to_string(i) + "]", i, s));
  }
  if (root.contains("lights")) {
    const json& a = r.array(root, "lights", "$", 1024);
    for (size_t i = 0; i < a.size(); ++i) r.light(a[i], "$.lights[" + std::to_string(i) + "]", s);
  }
  if (root.contains("spheres")) {
    const json& a = r.array(root, "spheres", "$");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.spheres[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"center", "radius", "material", "triangles"});
      Sphere o;
      r.opt(a[i], "center", p, o.center);
      r.opt(a[i], "radius", p, o.radius);
      r.opt(a[i], "triangles", p, o.triangles);
      r.opt_material(a[i], p, s, o.material);
      s.spheres.push_back(o);
    }
  }
  if (root.contains("planes")) {
    const json& a = r.array(root, "planes", "$");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.planes[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"center", "normal", "half_size", "material"});
      Plane o;
      r.opt(a[i], "center", p, o.center);
      r.opt(a[i], "normal", p, o.normal);
      r.opt(a[i], "half_size", p, o.half_size);
      r.opt_material(a[i], p, s, o.material);
      s.planes.push_back(o);
    }
  }
  if (root.contains("boxes")) {
    const json& a = r.array(root, "boxes", "$");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.boxes[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"min", "max", "material"});
      Box o;
      r.opt(a[i], "min", p, o.min);
      r.opt(a[i], "max", p, o.max);
      r.opt_material(a[i], p, s, o.material);
      s.boxes.push_back(o);
    }
  }
  if (root.contains("meshes")) {
    const json& a = r.array(root, "meshes", "$", 1024);
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.meshes[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"obj", "translate", "scale", "material"});
      MeshObject o;
      if (!a[i].contains("obj")) r.bad(p + ".obj", "required: the path of a Wavefront OBJ file");
      o.path = r.string(a[i]["obj"], p + ".obj");
      r.opt(a[i], "translate", p, o.translate);
      r.opt(a[i], "scale", p, o.scale);
      r.opt_material(a[i], p, s, o.material);
      s.meshes.push_back(o);
    }
  }
  try {
    validate(s);
  } catch (const Error& e) {
    throw Error(e.code(), source + ": " + e.what());
  }
  return s;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(ErrorCode::kIo, path + ": cannot open scene file; check the path");
  const auto size = static_cast<size_t>(in.tellg());
  if (size > kMaxSceneFileBytes) {
    throw Error(ErrorCode::kLimit, path + ": scene file is " + std::to_string(size) +
                                       " bytes; the limit is " + std::to_string(kMaxSceneFileBytes));
  }
  in.seekg(0);
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  Scene s = parse_scene(text, path);
  s.base_dir = std::filesystem::path(path).parent_path().string();
  return s;
}

}  // namespace phosphor::shade
