#include "host/shade/texture.h"

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numbers>

namespace phosphor::shade {

namespace {
int wrap(int i, int n) {
  const int r = i % n;
  return r < 0 ? r + n : r;
}
double lerp(double a, double b, double f) { return a + f * (b - a); }
}  // namespace

MappingBasis prepare_mapping(const Mapping& m) {
  MappingBasis r;
  r.kind = m.kind;
  r.origin = m.origin;
  r.axis = glm::normalize(m.axis);
  glm::dvec3 ref = m.reference - glm::dot(m.reference, r.axis) * r.axis;
  if (glm::dot(ref, ref) < 1e-24) {
    ref = std::abs(r.axis.x) < 0.9 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0};
    ref -= glm::dot(ref, r.axis) * r.axis;
  }
  r.a = glm::normalize(ref);
  r.b = glm::cross(r.axis, r.a);
  r.scale = m.scale;
  r.repeat = m.repeat;
  r.offset = m.offset;
  return r;
}

Texture checker_texture(std::string name, int size, int squares, float low, float high) {
  Texture t;
  t.name = std::move(name);
  t.width = t.height = size;
  t.channels = 1;
  t.texels.resize(static_cast<size_t>(size) * size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int cx = x * squares / size, cy = y * squares / size;
      t.texels[static_cast<size_t>(y) * size + x] = ((cx + cy) % 2) ? high : low;
    }
  }
  return t;
}

Texture noise_texture(std::string name, int size, int cells, uint32_t seed) {
  auto lattice = [&](int i, int j) {
    uint32_t x = static_cast<uint32_t>(wrap(i, cells)) * 73856093u ^ static_cast<uint32_t>(wrap(j, cells)) * 19349663u ^ seed * 83492791u;
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return (x >> 8) * (1.0 / 16777216.0);
  };
  Texture t;
  t.name = std::move(name);
  t.width = t.height = size;
  t.channels = 1;
  t.texels.resize(static_cast<size_t>(size) * size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double fx = static_cast<double>(x) * cells / size, fy = static_cast<double>(y) * cells / size;
      const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
      double sx = fx - ix, sy = fy - iy;
      sx = sx * sx * (3 - 2 * sx);  // smoothstep: continuous gradient across cells
      sy = sy * sy * (3 - 2 * sy);
      const double v = lerp(lerp(lattice(ix, iy), lattice(ix + 1, iy), sx),
                            lerp(lattice(ix, iy + 1), lattice(ix + 1, iy + 1), sx), sy);
      t.texels[static_cast<size_t>(y) * size + x] = static_cast<float>(v);
    }
  }
  return t;
}

}  // namespace phosphor::shade
