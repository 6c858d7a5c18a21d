// Triangle meshes: every scene object becomes one before rasterization, and the whole
// scene becomes one Geometry (shared vertex arrays, one object record per object).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "host/shade/scene.h"

namespace phosphor::shade {

inline constexpr size_t kMaxSceneTriangles = 4'000'000;
inline constexpr size_t kMaxObjFileBytes = 256u << 20;

struct Mesh {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;  // one per position, unit length
  std::vector<uint32_t> indices;    // three per triangle, counter-clockwise seen from outside
  int material = 0;
  bool closed = false;              // a solid's surface: back faces are never visible
};

Mesh tessellate(const Sphere& sphere, int stacks, int slices);
Mesh tessellate(const Sphere& sphere);  // at sphere.triangles (or the default)
Mesh tessellate(const Plane& plane);
Mesh tessellate(const Box& box);
// Reads an OBJ file with tinyobjloader, triangulates its faces, places it by scale and
// translation, and fills missing or zero normals from the faces. Errors name the file.
Mesh load_obj_mesh(const MeshObject& object, const std::string& base_dir);

struct SceneObject {
  enum class Kind { kSphere, kPlane, kBox, kMesh };
  Kind kind = Kind::kMesh;
  int source = 0;    // index into the scene's list of that kind
  int material = 0;
  bool closed = false;
  bool transparent = false;
  uint32_t first_triangle = 0;
  uint32_t triangle_count = 0;
};

// The scene as one triangle soup with per-triangle object ids.
struct Geometry {
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;
  std::vector<uint32_t> indices;          // three per triangle
  std::vector<uint32_t> triangle_object;  // object index per triangle
  std::vector<SceneObject> objects;
  glm::dvec3 bounds_min{0.0}, bounds_max{0.0};

  size_t triangle_count() const { return triangle_object.size(); }
  // Length of the bounding box diagonal (≥ tiny): the scale for relative tolerances.
  double extent() const;
};

Geometry build_geometry(const Scene& scene);
// Loose meshes as one Geometry (objects of kind kMesh, opaque; for tests and tools).
Geometry geometry_of(std::vector<Mesh> meshes);
// Back-compatible helper: every object of the scene as its own mesh.
std::vector<Mesh> scene_meshes(const Scene& scene);

}  // namespace phosphor::shade
