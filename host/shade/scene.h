// Scene description: camera, objects, materials, textures and lights of the seed's
// light-intensity model. Plain data; scene_json.h reads it, scene_validate.h checks it,
// renderer.h draws it.
//
// The model at a visible point, one component per colour channel:
//   I = k_d·I_a + Σ_lights V·I_p·f(d)·[k_d·(N·L) + w(θ)·cosⁿφ]
// with f(d) = 1/(d + d0) for positioned sources, f = 1 for directional ones, V the
// light's visibility (shadows), and transparent surfaces blended as r·I_t + (1 − r)·I_b.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

namespace phosphor::shade {

// Linear intensity or reflectivity per colour channel (r, g, b). A scene whose every
// colour has equal components is monochrome.
using Rgb = glm::dvec3;

struct Camera {
  glm::dvec3 eye{0.0, 1.0, 5.0};
  glm::dvec3 target{0.0, 0.5, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double fov_y_degrees = 45.0;
  double near_plane = 0.1;
  double far_plane = 100.0;
};

// How a pattern array is wrapped around an object: texture coordinates (u, v) from the
// world position of a surface point.
struct Mapping {
  enum class Kind { kPlanar, kSpherical, kCylindrical };
  Kind kind = Kind::kPlanar;
  glm::dvec3 origin{0.0};     // the designated position: centre (spherical/cylindrical) or corner (planar)
  glm::dvec3 axis{0.0, 1.0, 0.0};  // planar: the plane normal; spherical: pole; cylindrical: cylinder axis
  glm::dvec3 reference{1.0, 0.0, 0.0};  // direction of u = 0 (spherical/cylindrical) or of +u (planar)
  glm::dvec2 scale{1.0, 1.0};   // world size of one pattern repeat (planar: u and v; cylindrical: v)
  glm::dvec2 repeat{1.0, 1.0};  // repeats around (spherical/cylindrical u, spherical v)
  glm::dvec2 offset{0.0, 0.0};  // added to (u, v) before wrapping
};

// A pattern array, linear values, rows from the top, 1 or 3 channels, wrapped at the edges.
struct Texture {
  std::string name;
  int width = 1;
  int height = 1;
  int channels = 1;
  std::vector<float> texels;  // width·height·channels values
};

// A material's use of a texture: which one (index into Scene::textures) and how it is mapped.
struct TextureRef {
  int texture = -1;  // -1: none
  Mapping mapping;
  bool used() const { return texture >= 0; }
};

// w(θ), the fraction of incident light reflected specularly at incidence angle θ.
struct SpecularCurve {
  enum class Kind { kConstant, kTable, kFresnel };
  Kind kind = Kind::kConstant;
  double constant = 0.0;                           // kConstant: w
  std::vector<std::pair<double, double>> table;   // kTable: (θ in degrees, w), θ ascending, 0..90
  double ior = 1.5;                                // kFresnel: refractive index of the surface
  double scale = 1.0;                              // kFresnel: w = scale·F(θ)
};

struct Material {
  std::string name = "default";
  Rgb kd{0.7};              // diffuse reflectivity k_d (also scales the ambient term)
  SpecularCurve specular;   // w(θ)
  double exponent = 1.0;    // n of cosⁿφ, 0..1e6
  TextureRef pattern;       // multiplies k_d
  TextureRef reflectivity;  // multiplies w(θ)
  TextureRef bump;          // height field B(u, v) perturbing the normal (Blinn)
  double bump_height = 0.0; // world height of B = 1
  bool transparent = false;
  double r = 1.0;                 // weight of the surface's own intensity: I = r·I_t + (1 − r)·I_b
  double refraction_shift = 0.0;  // screen-space shift of I_b along the surface normal, in frame heights
};

enum class ShadowKind { kNone, kMap, kPolyhedra, kPattern };
enum class Sampling { kStratified, kHammersley };

struct Light {
  enum class Kind { kPoint, kDirectional, kRectangle, kDisc, kSphere };
  Kind kind = Kind::kPoint;
  glm::dvec3 position{2.0, 4.0, 3.0};    // point source; centre of a distributed one
  glm::dvec3 direction{0.0, -1.0, 0.0};  // directional: the way the light travels; disc: its normal
  glm::dvec3 edge_u{1.0, 0.0, 0.0};      // rectangle: the two edges (full lengths)
  glm::dvec3 edge_v{0.0, 0.0, 1.0};
  double radius = 0.5;                   // disc and sphere
  Rgb intensity{1.0};                    // I_p (a distributed source's total)
  double d0 = 1.0;                       // d0 of 1/(d + d0)
  int samples = 16;                      // distributed sources: sample points
  Sampling sampling = Sampling::kStratified;
  ShadowKind shadow = ShadowKind::kNone;
  int shadow_map_size = 1024;            // texels per side (per cube face for positioned sources)
  double shadow_bias = 1.5;              // in shadow-map texels: depth bias and normal offset
  int pattern_size = 256;                // shadow-pattern texels per side, per receiver surface

  bool distributed() const { return kind == Kind::kRectangle || kind == Kind::kDisc || kind == Kind::kSphere; }
};

// A point source of the seed: I_p/(d + d0) from `position`.
Light point_light(glm::dvec3 position, double intensity, double d0);

struct Sphere {
  glm::dvec3 center{0.0, 1.0, 0.0};
  double radius = 1.0;
  int material = 0;
  int triangles = 0;  // tessellation target; 0 picks a default (about 16k)
};

// A finite square patch of a plane: centre, unit normal, half the side length.
struct Plane {
  glm::dvec3 center{0.0, 0.0, 0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};
  double half_size = 10.0;
  int material = 0;
};

// An axis-aligned box.
struct Box {
  glm::dvec3 min{-0.5, 0.0, -0.5};
  glm::dvec3 max{0.5, 1.0, 0.5};
  int material = 0;
};

// A triangle mesh read from a Wavefront OBJ file, placed by scale then translation.
struct MeshObject {
  std::string path;  // as written in the scene, resolved against the scene file's folder
  glm::dvec3 translate{0.0};
  double scale = 1.0;
  int material = 0;
};

struct Scene {
  Camera camera;
  Rgb ambient{0.1};  // I_a
  std::vector<Material> materials{Material{}};
  std::vector<Texture> textures;
  std::vector<Light> lights;
  std::vector<Sphere> spheres;
  std::vector<Plane> planes;
  std::vector<Box> boxes;
  std::vector<MeshObject> meshes;
  std::string base_dir;  // folder that relative mesh paths start from ("" = working folder)
};

// The built-in scene of `phosphor demo`: a shiny sphere resting on a matte plane
// under one point light.
Scene default_scene();

}  // namespace phosphor::shade
