// The shadow tests' lane forms (ShadowPolyhedra::shadowed and ShadowMap::visibility on
// kLanes points at once) against one point at a time: a lane's answer must not depend on
// its neighbours, whether they share a bin or a cube face with it or not.
#include <gtest/gtest.h>

#include <cstdint>
#include <glm/geometric.hpp>
#include <vector>

#include "host/shade/mesh.h"
#include "host/shade/raster.h"
#include "host/shade/shadow_map.h"
#include "host/shade/shadow_polyhedra.h"

#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade {
namespace {

// Balls over a floor: shadows on the floor and on each other.
Geometry balls_on_a_floor() {
  Scene s;
  Material m;
  m.kd = Rgb{0.5};
  s.materials = {m};
  s.planes = {Plane{{0, 0, 0}, {0, 1, 0}, 4.0, 0}};
  s.spheres = {Sphere{{0, 0.6, 0}, 0.5, 0, 800}, Sphere{{0.9, 1.4, 0.3}, 0.3, 0, 400}};
  return build_geometry(s);
}

std::vector<uint32_t> all_triangles(const Geometry& g) {
  std::vector<uint32_t> ids(g.triangle_count());
  for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
  return ids;
}

// Deterministic points on and above the floor, in groups of kLanes: runs of close
// neighbours (one bin) and scattered ones (several bins, faces).
std::vector<glm::dvec3> probe_points() {
  std::vector<glm::dvec3> pts;
  uint32_t h = 12345;
  auto next = [&] {
    h = h * 1664525u + 1013904223u;
    return (h >> 8) * (1.0 / 16777216.0);
  };
  for (int g = 0; g < 400; ++g) {
    const bool scattered = g % 3 == 0;
    const glm::dvec3 base{next() * 3 - 1.5, g % 2 ? 0.0 : next() * 1.2, next() * 3 - 1.5};
    for (int i = 0; i < simd::kLanes; ++i) {
      pts.push_back(scattered ? glm::dvec3{next() * 3 - 1.5, next() * 1.2, next() * 3 - 1.5}
                              : base + glm::dvec3{0.002 * i, 0.0, 0.001 * i});
    }
  }
  return pts;
}

void expect_polyhedra_lanes_match(const LightSample& light) {
  const Geometry g = balls_on_a_floor();
  const ShadowPolyhedra poly(g, all_triangles(g), light);
  const std::vector<glm::dvec3> pts = probe_points();
  int shadowed = 0;
  for (size_t j = 0; j < pts.size(); j += simd::kLanes) {
    simd::V p[3];
    uint32_t receiver[simd::kLanes];
    simd::M test{};
    for (int i = 0; i < simd::kLanes; ++i) {
      for (int c = 0; c < 3; ++c) p[c][i] = pts[j + i][c];
      receiver[i] = (j / simd::kLanes + i) % 5 == 0 ? kNoTriangle : static_cast<uint32_t>((j + i) % g.triangle_count());
      test[i] = (j + i) % 7 == 3 ? 0 : -1;  // some lanes left out
    }
    const simd::M lanes = poly.shadowed(p, receiver, test);
    for (int i = 0; i < simd::kLanes; ++i) {
      const bool one = test[i] != 0 && poly.shadowed(pts[j + i], receiver[i]);
      EXPECT_EQ(lanes[i] != 0, one) << "point " << j + i;
      shadowed += one;
    }
  }
  EXPECT_GT(shadowed, 50);  // the probes do reach the shadows
  EXPECT_LT(shadowed, static_cast<int>(pts.size()) - 50);
}

TEST(ShadowLanes, PolyhedraOfAPointLightMatchOnePointAtATime) {
  expect_polyhedra_lanes_match(LightSample{{0.5, 4.0, 0.5}, false, Rgb{1.0}, 1.0});
}

TEST(ShadowLanes, PolyhedraOfADirectionalLightMatchOnePointAtATime) {
  expect_polyhedra_lanes_match(LightSample{glm::normalize(glm::dvec3{0.3, 1.0, -0.2}), true, Rgb{1.0}, 0.0});
}

void expect_map_lanes_match(const LightSample& light) {
  const Geometry g = balls_on_a_floor();
  const ShadowMap map(g, all_triangles(g), light, 128, 1.5, 1);
  const std::vector<glm::dvec3> pts = probe_points();
  int dark = 0;
  for (size_t j = 0; j < pts.size(); j += simd::kLanes) {
    simd::V p[3], n[3];
    simd::M want{};
    for (int i = 0; i < simd::kLanes; ++i) {
      const glm::dvec3 normal = glm::normalize(glm::dvec3{0.1 * i, 1.0, (j % 3) - 1.0});
      for (int c = 0; c < 3; ++c) {
        p[c][i] = pts[j + i][c];
        n[c][i] = normal[c];
      }
      want[i] = (j + i) % 7 == 3 ? 0 : -1;
    }
    const simd::V lanes = map.visibility(p, n, want);
    for (int i = 0; i < simd::kLanes; ++i) {
      simd::V p1[3], n1[3];
      for (int c = 0; c < 3; ++c) {
        p1[c] = simd::splat(p[c][i]);
        n1[c] = simd::splat(n[c][i]);
      }
      const double one = want[i] ? map.visibility(p1, n1, simd::M{} - 1)[0] : 1.0;
      EXPECT_EQ(lanes[i], one) << "point " << j + i;
      EXPECT_GE(one, 0.0);
      EXPECT_LE(one, 1.0);
      dark += one < 1.0;
    }
  }
  EXPECT_GT(dark, 50);
}

TEST(ShadowLanes, PointLightMapMatchesOnePointAtATime) {
  // Near the floor, so the probes fall on several of the six cube faces.
  expect_map_lanes_match(LightSample{{0.5, 1.2, 0.5}, false, Rgb{1.0}, 1.0});
}

TEST(ShadowLanes, DirectionalLightMapMatchesOnePointAtATime) {
  expect_map_lanes_match(LightSample{glm::normalize(glm::dvec3{0.3, 1.0, -0.2}), true, Rgb{1.0}, 0.0});
}

}  // namespace
}  // namespace phosphor::shade
