#include "host/shade/mesh.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <numbers>
#include <sstream>
#include <tiny_obj_loader.h>

#include "driver/error.h"

namespace phosphor::shade {

namespace {
constexpr int kDefaultSphereTriangles = 16000;

glm::dvec3 safe_normalize(const glm::dvec3& v, const glm::dvec3& fallback) {
  const double l2 = glm::dot(v, v);
  if (!(l2 > 1e-300) || !std::isfinite(l2)) return fallback;
  return v / std::sqrt(l2);
}
}  // namespace

Mesh tessellate(const Sphere& sphere, int stacks, int slices) {
  Mesh mesh;
  mesh.material = sphere.material;
  mesh.closed = true;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = std::numbers::pi * i / stacks;  // from +y down
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / slices;
      const glm::dvec3 n{std::sin(theta) * std::cos(phi), std::cos(theta),
                         -std::sin(theta) * std::sin(phi)};
      mesh.normals.push_back(n);
      mesh.positions.push_back(sphere.center + sphere.radius * n);
    }
  }
  const int row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = i * row + j, b = a + row, c = b + 1, d = a + 1;
      if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, b, d});
      if (i != stacks - 1) mesh.indices.insert(mesh.indices.end(), {d, b, c});
    }
  }
  return mesh;
}

namespace {
int sphere_stacks(const Sphere& sphere) {
  const int target = sphere.triangles > 0 ? sphere.triangles : kDefaultSphereTriangles;
  // A UV sphere with slices = 2·stacks has about 4·stacks² triangles.
  return std::clamp(static_cast<int>(std::lround(std::sqrt(target / 4.0))), 4, 1000);
}
}  // namespace

Mesh tessellate(const Sphere& sphere) {
  const int stacks = sphere_stacks(sphere);
  return tessellate(sphere, stacks, 2 * stacks);
}

Mesh tessellate(const Plane& plane) {
  Mesh mesh;
  mesh.material = plane.material;
  const glm::dvec3 n = glm::normalize(plane.normal);
  // Any vector not parallel to n gives the patch's in-plane axes.
  const glm::dvec3 helper = std::abs(n.y) < 0.9 ? glm::dvec3{0, 1, 0} : glm::dvec3{1, 0, 0};
  const glm::dvec3 u = glm::normalize(glm::cross(helper, n)) * plane.half_size;
  const glm::dvec3 v = glm::cross(n, u);
  mesh.positions = {plane.center - u - v, plane.center + u - v, plane.center + u + v,
                    plane.center - u + v};
  mesh.normals.assign(4, n);
  // Winding chosen so the triangles face along n.
  mesh.indices = {0, 1, 2, 0, 2, 3};
  if (glm::dot(glm::cross(mesh.positions[1] - mesh.positions[0], mesh.positions[2] - mesh.positions[0]), n) < 0) {
    mesh.indices = {0, 2, 1, 0, 3, 2};
  }
  return mesh;
}

Mesh tessellate(const Box& box) {
  Mesh mesh;
  mesh.material = box.material;
  mesh.closed = true;
  const glm::dvec3 lo = box.min, hi = box.max;
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      glm::dvec3 n{0.0};
      n[axis] = side ? 1.0 : -1.0;
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
      for (int k = 0; k < 4; ++k) {
        glm::dvec3 p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[a] = (k == 1 || k == 2) ? hi[a] : lo[a];
        p[b] = (k >= 2) ? hi[b] : lo[b];
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
      }
      const glm::dvec3 e1 = mesh.positions[base + 1] - mesh.positions[base];
      const glm::dvec3 e2 = mesh.positions[base + 2] - mesh.positions[base];
      if (glm::dot(glm::cross(e1, e2), n) > 0) {
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        mesh.indices.insert(mesh.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
  return mesh;
}

Mesh load_obj_mesh(const MeshObject& object, const std::string& base_dir) {
  namespace fs = std::filesystem;
  fs::path path(object.path);
  if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
  const std::string name = path.string();
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error(ErrorCode::kIo, name + ": cannot open OBJ mesh (" + ec.message() + "); check the path");
  if (size > kMaxObjFileBytes) {
    throw Error(ErrorCode::kLimit, name + ": OBJ file is " + std::to_string(size) + " bytes; the limit is " +
                                       std::to_string(kMaxObjFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kIo, name + ": cannot open OBJ mesh; check the path");
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // Materials of the OBJ are ignored (the scene assigns one): no .mtl reader is given.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true);
  if (!ok) throw Error(ErrorCode::kInvalidInput, name + ": not a readable OBJ file: " + err);

  const size_t vcount = attrib.vertices.size() / 3;
  for (size_t i = 0; i < attrib.vertices.size(); ++i) {
    if (!std::isfinite(attrib.vertices[i])) {
      throw Error(ErrorCode::kInvalidInput, name + ": vertex " + std::to_string(i / 3 + 1) +
                                                " has a non-finite coordinate; fix the 'v' line");
    }
  }
  size_t tri_count = 0;
  for (const auto& s : shapes) tri_count += s.mesh.indices.size() / 3;
  if (tri_count > kMaxSceneTriangles) {
    throw Error(ErrorCode::kLimit, name + ": " + std::to_string(tri_count) + " triangles; the limit is " +
                                       std::to_string(kMaxSceneTriangles));
  }
  if (tri_count == 0) throw Error(ErrorCode::kInvalidInput, name + ": the OBJ file has no faces; add 'f' lines");

  auto vertex = [&](int i) {
    return glm::dvec3{attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]} *
               object.scale +
           object.translate;
  };
  // Smooth normals for vertices the file gives none: area-weighted face normals.
  std::vector<glm::dvec3> smooth(vcount, glm::dvec3{0.0});
  for (const auto& s : shapes) {
    for (size_t f = 0; f + 2 < s.mesh.indices.size(); f += 3) {
      const int i0 = s.mesh.indices[f].vertex_index, i1 = s.mesh.indices[f + 1].vertex_index,
                i2 = s.mesh.indices[f + 2].vertex_index;
      if (i0 < 0 || i1 < 0 || i2 < 0 || static_cast<size_t>(std::max({i0, i1, i2})) >= vcount) {
        throw Error(ErrorCode::kInvalidInput, name + ": face " + std::to_string(f / 3 + 1) +
                                                  " refers to a vertex that does not exist");
      }
      const glm::dvec3 c = glm::cross(vertex(i1) - vertex(i0), vertex(i2) - vertex(i0));
      smooth[i0] += c;
      smooth[i1] += c;
      smooth[i2] += c;
    }
  }
  Mesh mesh;
  mesh.material = object.material;
  const double sign = object.scale < 0 ? -1.0 : 1.0;
  for (const auto& s : shapes) {
    for (size_t f = 0; f + 2 < s.mesh.indices.size(); f += 3) {
      glm::dvec3 p[3];
      for (int k = 0; k < 3; ++k) p[k] = vertex(s.mesh.indices[f + k].vertex_index);
      const glm::dvec3 face = safe_normalize(glm::cross(p[1] - p[0], p[2] - p[0]), {0, 0, 1});
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t idx = s.mesh.indices[f + k];
        glm::dvec3 n{0.0};
        // In size_t: an OBJ may name normal 1333333333, and 3·that overflows int
        // (found by fuzz/obj_fuzzer, regression input fuzz/regressions/obj/).
        const size_t ni = idx.normal_index >= 0 ? 3 * static_cast<size_t>(idx.normal_index) : 0;
        if (idx.normal_index >= 0 && ni + 2 < attrib.normals.size()) {
          n = sign * glm::dvec3{attrib.normals[ni], attrib.normals[ni + 1], attrib.normals[ni + 2]};
        } else {
          n = smooth[idx.vertex_index];
        }
        mesh.normals.push_back(safe_normalize(n, face));
        mesh.positions.push_back(p[k]);
        mesh.indices.push_back(static_cast<uint32_t>(mesh.indices.size()));
      }
    }
  }
  return mesh;
}

double Geometry::extent() const {
  const double e = glm::length(bounds_max - bounds_min);
  return e > 1e-30 && std::isfinite(e) ? e : 1e-30;
}

std::vector<Mesh> scene_meshes(const Scene& scene) {
  std::vector<Mesh> meshes;
  for (const Sphere& s : scene.spheres) meshes.push_back(tessellate(s));
  for (const Plane& p : scene.planes) meshes.push_back(tessellate(p));
  for (const Box& b : scene.boxes) meshes.push_back(tessellate(b));
  for (const MeshObject& m : scene.meshes) meshes.push_back(load_obj_mesh(m, scene.base_dir));
  return meshes;
}

namespace {
void finish_bounds(Geometry& g) {
  if (!g.positions.empty()) {
    g.bounds_min = g.bounds_max = g.positions[0];
    for (const glm::dvec3& p : g.positions) {
      g.bounds_min = glm::min(g.bounds_min, p);
      g.bounds_max = glm::max(g.bounds_max, p);
    }
  }
}

void append(Geometry& g, Mesh&& mesh, SceneObject o) {
  o.material = mesh.material;
  o.closed = mesh.closed;
  o.first_triangle = static_cast<uint32_t>(g.triangle_object.size());
  o.triangle_count = static_cast<uint32_t>(mesh.indices.size() / 3);
  const uint32_t base = static_cast<uint32_t>(g.positions.size());
  const uint32_t object_id = static_cast<uint32_t>(g.objects.size());
  g.positions.insert(g.positions.end(), mesh.positions.begin(), mesh.positions.end());
  g.normals.insert(g.normals.end(), mesh.normals.begin(), mesh.normals.end());
  for (uint32_t i : mesh.indices) g.indices.push_back(base + i);
  g.triangle_object.insert(g.triangle_object.end(), o.triangle_count, object_id);
  g.objects.push_back(o);
}
}  // namespace

Geometry geometry_of(std::vector<Mesh> meshes) {
  Geometry g;
  for (Mesh& m : meshes) append(g, std::move(m), SceneObject{});
  finish_bounds(g);
  return g;
}

Geometry build_geometry(const Scene& scene) {
  Geometry g;
  // Bound the analytic objects' triangles before tessellating any of them.
  size_t planned = 2 * scene.planes.size() + 12 * scene.boxes.size();
  for (const Sphere& s : scene.spheres) planned += 4 * static_cast<size_t>(sphere_stacks(s)) * sphere_stacks(s);
  if (planned > kMaxSceneTriangles) {
    throw Error(ErrorCode::kLimit, "scene: the spheres, planes and boxes need " + std::to_string(planned) +
                                       " triangles; the limit is " + std::to_string(kMaxSceneTriangles) +
                                       "; lower the spheres' 'triangles'");
  }
  size_t triangles = 0;
  auto add = [&](Mesh&& mesh, SceneObject::Kind kind, int source) {
    triangles += mesh.indices.size() / 3;
    if (triangles > kMaxSceneTriangles) {
      throw Error(ErrorCode::kLimit, "scene: " + std::to_string(triangles) +
                                         "+ triangles; the limit is " + std::to_string(kMaxSceneTriangles) +
                                         "; lower the spheres' 'triangles' or simplify the meshes");
    }
    SceneObject o;
    o.kind = kind;
    o.source = source;
    o.transparent = scene.materials[mesh.material].transparent;
    append(g, std::move(mesh), o);
  };
  for (size_t i = 0; i < scene.spheres.size(); ++i) add(tessellate(scene.spheres[i]), SceneObject::Kind::kSphere, static_cast<int>(i));
  for (size_t i = 0; i < scene.planes.size(); ++i) add(tessellate(scene.planes[i]), SceneObject::Kind::kPlane, static_cast<int>(i));
  for (size_t i = 0; i < scene.boxes.size(); ++i) add(tessellate(scene.boxes[i]), SceneObject::Kind::kBox, static_cast<int>(i));
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    add(load_obj_mesh(scene.meshes[i], scene.base_dir), SceneObject::Kind::kMesh, static_cast<int>(i));
  }
  finish_bounds(g);
  return g;
}

}  // namespace phosphor::shade
