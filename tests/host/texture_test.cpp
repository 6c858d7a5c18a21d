#include "host/shade/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

// The lane functions take vectors by value; every call here is inlined.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {
namespace {

using simd::kLanes;
using simd::V;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The mappings one point at a time with glm and libm: the definitions the lanes implement.
glm::dvec2 reference_uv(const MappingBasis& m, const glm::dvec3& p) {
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

glm::dvec3 reference_bump(const glm::dvec3& n, const glm::dvec3& pu, const glm::dvec3& pv, glm::dvec2 g) {
  if (g.x == 0.0 && g.y == 0.0) return n;
  const glm::dvec3 c = glm::cross(pu, pv);
  const double area = glm::length(c);
  if (!(area > 0.0) || !std::isfinite(area)) return n;
  const glm::dvec3 np = n + (g.x * glm::cross(n, pv) - g.y * glm::cross(n, pu)) / area;
  const double len2 = glm::dot(np, np);
  if (!(len2 > 1e-24) || !std::isfinite(len2)) return n;
  return np / std::sqrt(len2);
}

MappingBasis mapping(Mapping::Kind kind) {
  Mapping m;
  m.kind = kind;
  m.origin = {0.25, -0.5, 1.0};
  m.axis = {0.2, 1.0, -0.3};
  m.reference = {1.0, 0.1, 0.4};
  m.scale = {0.7, 1.3};
  m.repeat = {3.0, 2.0};
  m.offset = {0.125, -0.25};
  return prepare_mapping(m);
}

// Points around the mapping's origin: a dense shell, the poles, the axis and the centre.
std::vector<glm::dvec3> points_around(const MappingBasis& m) {
  std::vector<glm::dvec3> pts;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j <= 32; ++j) {
      const double phi = kTwoPi * i / 64, theta = std::numbers::pi * j / 32, r = 0.5 + 0.01 * i;
      pts.push_back(m.origin + r * (std::sin(theta) * (std::cos(phi) * m.a + std::sin(phi) * m.b) + std::cos(theta) * m.axis));
    }
  }
  for (double t : {-2.0, -1e-9, 0.0, 1e-9, 2.0}) pts.push_back(m.origin + t * m.axis);
  pts.push_back(m.origin + 1e-300 * m.a);
  return pts;
}

// Runs f(p lanes, first index) over pts in groups of kLanes (the last group repeats the last point).
template <typename F>
void for_lanes(const std::vector<glm::dvec3>& pts, F&& f) {
  for (size_t i = 0; i < pts.size(); i += kLanes) {
    V p[3];
    for (int l = 0; l < kLanes; ++l) {
      const glm::dvec3& q = pts[std::min(i + l, pts.size() - 1)];
      for (int c = 0; c < 3; ++c) p[c][l] = q[c];
    }
    f(p, i);
  }
}

// Planar coordinates are the scalar formula bit for bit; spherical and cylindrical ones
// differ from libm's atan2 and acos by a few ulp.
TEST(Texture, MappingsMatchTheScalarFormulas) {
  for (Mapping::Kind kind : {Mapping::Kind::kPlanar, Mapping::Kind::kSpherical, Mapping::Kind::kCylindrical}) {
    const MappingBasis m = mapping(kind);
    const std::vector<glm::dvec3> pts = points_around(m);
    double worst = 0;
    for_lanes(pts, [&](const V p[3], size_t i) {
      V uv[2], fuv[2], pu[3], pv[3];
      map_uv(m, p, uv);
      map_uv_frame(m, p, fuv, pu, pv);
      for (int l = 0; l < kLanes && i + l < pts.size(); ++l) {
        const glm::dvec2 ref = reference_uv(m, pts[i + l]);
        worst = std::max({worst, std::abs(uv[0][l] - ref.x), std::abs(uv[1][l] - ref.y)});
        EXPECT_EQ(fuv[0][l], uv[0][l]);
        EXPECT_EQ(fuv[1][l], uv[1][l]);
        for (int c = 0; c < 3 && kind == Mapping::Kind::kPlanar; ++c) {
          EXPECT_EQ(pu[c][l], m.a[c] * m.scale.x);
          EXPECT_EQ(pv[c][l], m.b[c] * m.scale.y);
        }
      }
    });
    // u and v are O(1): a few ulp of atan2 and acos, scaled by repeat/2π.
    EXPECT_LE(worst, kind == Mapping::Kind::kPlanar ? 0.0 : 2e-15) << static_cast<int>(kind);
  }
}

// P(u, v) back from the mapping's definition, to check the derivatives by differences.
TEST(Texture, FrameDerivativesAreThoseOfThePosition) {
  const MappingBasis m = mapping(Mapping::Kind::kSpherical);
  const double r = 0.8, theta = 1.1, phi = 0.7, h = 1e-6;
  auto at = [&](double du, double dv) {
    const double ph = phi + du * kTwoPi / m.repeat.x, th = theta + dv * std::numbers::pi / m.repeat.y;
    return m.origin + r * (std::sin(th) * (std::cos(ph) * m.a + std::sin(ph) * m.b) + std::cos(th) * m.axis);
  };
  const glm::dvec3 p = at(0, 0);
  const V lanes[3] = {simd::splat(p.x), simd::splat(p.y), simd::splat(p.z)};
  V uv[2], pu[3], pv[3];
  map_uv_frame(m, lanes, uv, pu, pv);
  const glm::dvec3 du = (at(h, 0) - at(-h, 0)) / (2 * h), dv = (at(0, h) - at(0, -h)) / (2 * h);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pu[c][0], du[c], 1e-6);
    EXPECT_NEAR(pv[c][0], dv[c], 1e-6);
  }
}

TEST(Texture, FramesAreZeroWhereTheMappingIsSingular) {
  for (Mapping::Kind kind : {Mapping::Kind::kSpherical, Mapping::Kind::kCylindrical}) {
    const MappingBasis m = mapping(kind);
    for (double t : {-1.0, 0.0, 1.0}) {
      if (kind == Mapping::Kind::kCylindrical && t != 0.0) continue;  // the cylinder's axis is singular everywhere
      const glm::dvec3 q = m.origin + t * m.axis;
      const V p[3] = {simd::splat(q.x), simd::splat(q.y), simd::splat(q.z)};
      V uv[2], pu[3], pv[3];
      map_uv_frame(m, p, uv, pu, pv);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(pu[c][0], 0.0) << t;
      if (kind == Mapping::Kind::kSpherical) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(pv[c][0], 0.0) << t;
      }
      EXPECT_TRUE(std::isfinite(uv[0][0]) && std::isfinite(uv[1][0])) << t;
    }
  }
}

TEST(Texture, NonFiniteInputsGiveNoUndefinedBehaviourAndSampleToFiniteValues) {
  const double inf = __builtin_inf(), nan = __builtin_nan("");
  const Texture t = noise_texture("n", 16, 4, 3);
  for (Mapping::Kind kind : {Mapping::Kind::kPlanar, Mapping::Kind::kSpherical, Mapping::Kind::kCylindrical}) {
    const MappingBasis m = mapping(kind);
    const V p[3] = {V{inf, nan, -inf, 1e300}, V{0.0, 1.0, inf, 1e300}, V{nan, 2.0, 0.0, -1e300}};
    V uv[2], pu[3], pv[3], s, g[2];
    map_uv_frame(m, p, uv, pu, pv);
    sample(t, uv[0], uv[1], 0, 1, &s);
    gradient(t, uv[0], uv[1], g);
    V n[3] = {simd::splat(0.0), simd::splat(0.0), simd::splat(1.0)};
    bump_normal(n, pu, pv, g[0], g[1]);
    for (int l = 0; l < kLanes; ++l) {
      EXPECT_TRUE(std::isfinite(s[l])) << static_cast<int>(kind) << " lane " << l;
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(n[c][l])) << static_cast<int>(kind) << " lane " << l;
    }
  }
}

TEST(Texture, BumpNormalIsTheScalarFormulaBitForBit) {
  const MappingBasis m = mapping(Mapping::Kind::kSpherical);
  const std::vector<glm::dvec3> pts = points_around(m);
  for_lanes(pts, [&](const V p[3], size_t i) {
    V uv[2], pu[3], pv[3];
    map_uv_frame(m, p, uv, pu, pv);
    V n[3], bu, bv;
    for (int l = 0; l < kLanes; ++l) {
      const glm::dvec3 unit = glm::normalize(glm::dvec3{p[0][l], p[1][l], p[2][l]} - m.origin + glm::dvec3{1e-3, 0, 0});
      for (int c = 0; c < 3; ++c) n[c][l] = unit[c];
      bu[l] = 0.3 * std::sin(7.0 * uv[0][l]) * (l == 3 ? 0.0 : 1.0);
      bv[l] = -0.2 * std::cos(5.0 * uv[1][l]) * (l == 3 ? 0.0 : 1.0);  // lane 3: no perturbation
    }
    const V n_before[3] = {n[0], n[1], n[2]};
    bump_normal(n, pu, pv, bu, bv);
    for (int l = 0; l < kLanes && i + l < pts.size(); ++l) {
      const glm::dvec3 ref = reference_bump({n_before[0][l], n_before[1][l], n_before[2][l]}, {pu[0][l], pu[1][l], pu[2][l]},
                                            {pv[0][l], pv[1][l], pv[2][l]}, {bu[l], bv[l]});
      for (int c = 0; c < 3; ++c) EXPECT_EQ(n[c][l], ref[c]) << i + l;
    }
  });
}

TEST(Texture, BumpTiltsTheNormalDownTheSlope) {
  // A floor z = 0 with u along x, v along y: height rising along +u tilts N toward −x.
  V n[3] = {simd::splat(0.0), simd::splat(0.0), simd::splat(1.0)};
  const V pu[3] = {simd::splat(1.0), simd::splat(0.0), simd::splat(0.0)};
  const V pv[3] = {simd::splat(0.0), simd::splat(1.0), simd::splat(0.0)};
  bump_normal(n, pu, pv, simd::splat(0.75), simd::splat(0.0));
  EXPECT_DOUBLE_EQ(n[0][0], -0.6);
  EXPECT_DOUBLE_EQ(n[1][0], 0.0);
  EXPECT_DOUBLE_EQ(n[2][0], 0.8);
  // A singular frame (pu ∥ pv) keeps the normal.
  V m[3] = {simd::splat(0.0), simd::splat(0.0), simd::splat(1.0)};
  bump_normal(m, pu, pu, simd::splat(0.75), simd::splat(0.5));
  EXPECT_EQ(m[0][0], 0.0);
  EXPECT_EQ(m[2][0], 1.0);
}

}  // namespace
}  // namespace phosphor::shade
