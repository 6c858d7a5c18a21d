#include "host/shade/scene_json.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "driver/error.h"
#include "host/shade/renderer.h"

namespace phosphor::shade {

namespace {
using nlohmann::json;

struct Reader {
  std::string source;

  [[noreturn]] void bad(const std::string& path, const std::string& what) const {
    throw Error(ErrorCode::kInvalidInput, source + ": " + path + ": " + what);
  }

  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) bad(path, "expected a number, got " + std::string(j.type_name()));
    return j.get<double>();
  }

  glm::dvec3 vec3(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) bad(path, "expected an array of 3 numbers, e.g. [0, 1, 0]");
    return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
  }

  void check_keys(const json& j, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) bad(path, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool known = false;
      for (const char* k : keys) known = known || it.key() == k;
      if (!known) {
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        bad(path + "." + it.key(), "unknown key; known keys here: " + list);
      }
    }
  }

  void opt(const json& j, const char* key, const std::string& path, double& out) const {
    if (j.contains(key)) out = number(j[key], path + "." + key);
  }
  void opt(const json& j, const char* key, const std::string& path, glm::dvec3& out) const {
    if (j.contains(key)) out = vec3(j[key], path + "." + key);
  }
  void opt_material(const json& j, const std::string& path, const Scene& s, int& out) const {
    if (!j.contains("material")) return;
    const json& m = j["material"];
    const std::string p = path + ".material";
    if (m.is_number_integer()) {
      out = m.get<int>();
      return;
    }
    if (m.is_string()) {
      for (size_t i = 0; i < s.materials.size(); ++i) {
        if (s.materials[i].name == m.get<std::string>()) {
          out = static_cast<int>(i);
          return;
        }
      }
      bad(p, "no material named '" + m.get<std::string>() + "'; define it under $.materials");
    }
    bad(p, "expected a material name or index");
  }

  const json& array(const json& j, const char* key, const std::string& path) const {
    const json& a = j[key];
    if (!a.is_array()) bad(path + "." + key, "expected an array");
    if (a.size() > kMaxSceneObjects) {
      bad(path + "." + key, "holds " + std::to_string(a.size()) + " entries; the limit is " +
                                std::to_string(kMaxSceneObjects));
    }
    return a;
  }
};
}  // namespace

Scene parse_scene(const std::string& text, const std::string& source) {
  Reader r{source};
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::kInvalidInput,
                source + ": not valid JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  }
  r.check_keys(root, "$", {"camera", "ambient", "materials", "lights", "spheres", "planes"});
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
  r.opt(root, "ambient", "$", s.ambient);
  if (root.contains("materials")) {
    s.materials.clear();
    const json& a = r.array(root, "materials", "$");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.materials[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"name", "kd", "specular", "exponent"});
      Material m;
      m.name = "material" + std::to_string(i);
      if (a[i].contains("name")) {
        if (!a[i]["name"].is_string()) r.bad(p + ".name", "expected a string");
        m.name = a[i]["name"].get<std::string>();
      }
      r.opt(a[i], "kd", p, m.kd);
      r.opt(a[i], "specular", p, m.specular);
      r.opt(a[i], "exponent", p, m.exponent);
      s.materials.push_back(m);
    }
  }
  if (root.contains("lights")) {
    const json& a = r.array(root, "lights", "$");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.lights[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"type", "position", "intensity", "d0"});
      if (a[i].contains("type") && a[i]["type"] != "point") {
        r.bad(p + ".type", "unknown light type; supported: \"point\"");
      }
      PointLight l;
      r.opt(a[i], "position", p, l.position);
      r.opt(a[i], "intensity", p, l.intensity);
      r.opt(a[i], "d0", p, l.d0);
      s.lights.push_back(l);
    }
  }
  if (root.contains("spheres")) {
    const json& a = r.array(root, "spheres", "$");
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string p = "$.spheres[" + std::to_string(i) + "]";
      r.check_keys(a[i], p, {"center", "radius", "material"});
      Sphere o;
      r.opt(a[i], "center", p, o.center);
      r.opt(a[i], "radius", p, o.radius);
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
  return parse_scene(text, path);
}

}  // namespace phosphor::shade
