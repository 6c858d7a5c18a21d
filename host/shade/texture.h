// Pattern arrays wrapped around objects: planar, spherical and cylindrical mappings
// from a world position to texture coordinates (with the surface derivatives Pu, Pv a
// bump map needs), wrapped bilinear lookup, and Blinn's normal perturbation.
#pragma once

#include <glm/vec2.hpp>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string>

#include "host/shade/scene.h"

namespace phosphor::shade {

// A Mapping with its axes made orthonormal once, so per-pixel work is a few dot products.
struct MappingBasis {
  Mapping::Kind kind = Mapping::Kind::kPlanar;
  glm::dvec3 origin{0.0};
  glm::dvec3 axis{0.0, 1.0, 0.0};
  glm::dvec3 a{1.0, 0.0, 0.0};  // u = 0 / +u direction
  glm::dvec3 b{0.0, 0.0, 1.0};  // axis × a
  glm::dvec2 scale{1.0};
  glm::dvec2 repeat{1.0};
  glm::dvec2 offset{0.0};
};
MappingBasis prepare_mapping(const Mapping& m);

// Texture coordinates of p and the world-space derivatives of the surface position
// with respect to u and v (zero where the mapping is singular: a pole, the axis).
struct UvFrame {
  glm::dvec2 uv{0.0};
  glm::dvec3 pu{0.0};
  glm::dvec3 pv{0.0};
};
glm::dvec2 map_uv(const MappingBasis& m, const glm::dvec3& p);
UvFrame map_uv_frame(const MappingBasis& m, const glm::dvec3& p);

// Wrapped bilinear lookup of channel c at texture coordinates uv (one repeat = [0,1)).
// Written as nested a + f·(b − a) so a constant texture returns its value exactly.
double sample(const Texture& t, glm::dvec2 uv, int channel);
Rgb sample_rgb(const Texture& t, glm::dvec2 uv);
// dB/du and dB/dv of channel 0 by central differences one texel apart.
glm::dvec2 gradient(const Texture& t, glm::dvec2 uv);

// Blinn (1978): N' = N + (B_u·(N×P_v) − B_v·(N×P_u)) / |P_u×P_v|, renormalised; N is
// returned unchanged when the perturbation is zero or the frame is singular.
glm::dvec3 bump_normal(const glm::dvec3& n, const UvFrame& f, glm::dvec2 dbdudv);

// A w×h grey pattern from a generator: a checkerboard of `squares`×`squares` cells
// alternating low/high, or smooth value noise with `cells` lattice cells per side.
Texture checker_texture(std::string name, int size, int squares, float low, float high);
Texture noise_texture(std::string name, int size, int cells, uint32_t seed);

}  // namespace phosphor::shade
