#include "host/shade/texture.h"

#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numbers>

namespace phosphor::shade {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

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

glm::dvec2 map_uv(const MappingBasis& m, const glm::dvec3& p) {
  const glm::dvec3 d = p - m.origin;
  switch (m.kind) {
    case Mapping::Kind::kPlanar:
      return glm::dvec2{glm::dot(d, m.a) / m.scale.x, glm::dot(d, m.b) / m.scale.y} + m.offset;
    case Mapping::Kind::kSpherical: {
      const double r = glm::length(d);
      if (!(r > 0)) return m.offset;
      const double phi = std::atan2(glm::dot(d, m.b), glm::dot(d, m.a));
      const double theta = std::acos(std::fmax(-1.0, std::fmin(1.0, glm::dot(d, m.axis) / r)));
      return glm::dvec2{phi / kTwoPi * m.repeat.x, theta / std::numbers::pi * m.repeat.y} + m.offset;
    }
    case Mapping::Kind::kCylindrical: {
      const double phi = std::atan2(glm::dot(d, m.b), glm::dot(d, m.a));
      return glm::dvec2{phi / kTwoPi * m.repeat.x, glm::dot(d, m.axis) / m.scale.y} + m.offset;
    }
  }
  return m.offset;
}

UvFrame map_uv_frame(const MappingBasis& m, const glm::dvec3& p) {
  UvFrame f;
  f.uv = map_uv(m, p);
  const glm::dvec3 d = p - m.origin;
  switch (m.kind) {
    case Mapping::Kind::kPlanar:
      f.pu = m.a * m.scale.x;
      f.pv = m.b * m.scale.y;
      break;
    case Mapping::Kind::kSpherical: {
      const double r = glm::length(d);
      if (!(r > 0)) break;
      const double ca = glm::dot(d, m.a), cb = glm::dot(d, m.b), cz = glm::dot(d, m.axis);
      const double rxy = std::sqrt(ca * ca + cb * cb);
      if (!(rxy > 1e-12 * r)) break;  // at a pole the longitude has no derivative
      const double cos_phi = ca / rxy, sin_phi = cb / rxy;
      const double cos_t = cz / r, sin_t = rxy / r;
      f.pu = (kTwoPi / m.repeat.x) * r * sin_t * (-sin_phi * m.a + cos_phi * m.b);
      f.pv = (std::numbers::pi / m.repeat.y) * r *
             (cos_t * cos_phi * m.a + cos_t * sin_phi * m.b - sin_t * m.axis);
      break;
    }
    case Mapping::Kind::kCylindrical: {
      const double ca = glm::dot(d, m.a), cb = glm::dot(d, m.b);
      const double rxy = std::sqrt(ca * ca + cb * cb);
      if (!(rxy > 0)) break;
      f.pu = (kTwoPi / m.repeat.x) * (-cb * m.a + ca * m.b);
      f.pv = m.axis * m.scale.y;
      break;
    }
  }
  return f;
}

glm::dvec3 bump_normal(const glm::dvec3& n, const UvFrame& f, glm::dvec2 g) {
  if (g.x == 0.0 && g.y == 0.0) return n;
  const glm::dvec3 c = glm::cross(f.pu, f.pv);
  const double area = glm::length(c);
  if (!(area > 0.0) || !std::isfinite(area)) return n;
  const glm::dvec3 np = n + (g.x * glm::cross(n, f.pv) - g.y * glm::cross(n, f.pu)) / area;
  const double len2 = glm::dot(np, np);
  if (!(len2 > 1e-24) || !std::isfinite(len2)) return n;
  return np / std::sqrt(len2);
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
