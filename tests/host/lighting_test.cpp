#include "host/shade/lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace phosphor::shade {
namespace {

// Hand-computed points of the seed's model. Surface at the origin facing +y.
const SurfacePoint kPoint{{0, 0, 0}, {0, 1, 0}};

TEST(Lighting, AmbientIsKdTimesIa) {
  EXPECT_DOUBLE_EQ(ambient_term(Material{"m", 0.6, 0, 1}, 0.5), 0.3);
}

TEST(Lighting, DiffuseOverheadLight) {
  // d = 3, d0 = 1: I = kd·Ip/(d+d0)·(N·L) = 0.8·2/4·1 = 0.4
  const PointLight light{{0, 3, 0}, 2.0, 1.0};
  EXPECT_DOUBLE_EQ(diffuse_term(Material{"m", 0.8, 0, 1}, light, kPoint), 0.4);
}

TEST(Lighting, DiffuseAt60DegreesFollowsLambert) {
  // Light at distance 2 at 60° from the normal: N·L = 0.5; 1·1/(2+0)·0.5 = 0.25
  const PointLight light{{2 * std::sin(M_PI / 3), 2 * std::cos(M_PI / 3), 0}, 1.0, 0.0};
  EXPECT_NEAR(diffuse_term(Material{"m", 1.0, 0, 1}, light, kPoint), 0.25, 1e-12);
}

TEST(Lighting, NoLightFromBehindTheSurface) {
  const PointLight light{{0, -3, 0}, 2.0, 1.0};
  const Material m{"m", 0.8, 1.0, 10};
  EXPECT_EQ(diffuse_term(m, light, kPoint), 0.0);
  EXPECT_EQ(specular_term(m, light, kPoint, {0, 5, 0}), 0.0);
}

TEST(Lighting, SpecularAtTheMirrorDirectionIsFull) {
  // Light at (-1,1,0)·√2/… mirrored to (1,1,0): viewer on R gets cos φ = 1.
  const PointLight light{{-1, 1, 0}, 1.0, 0.0};
  const double d = std::sqrt(2.0);
  const Material m{"m", 0.0, 0.5, 20};
  EXPECT_NEAR(specular_term(m, light, kPoint, {3, 3, 0}), 0.5 / d, 1e-12);
}

TEST(Lighting, SpecularFallsAsCosToTheN) {
  // Light straight above (R = +y); viewer at 30° off R: cos φ = cos 30°.
  const PointLight light{{0, 1, 0}, 1.0, 1.0};  // Ip/(d+d0) = 1/2
  const Material m{"m", 0.0, 0.8, 5};
  const glm::dvec3 eye{std::sin(M_PI / 6), std::cos(M_PI / 6), 0};
  EXPECT_NEAR(specular_term(m, light, kPoint, eye), 0.5 * 0.8 * std::pow(std::cos(M_PI / 6), 5), 1e-12);
}

TEST(Lighting, CompleteModelSumsTheTerms) {
  const std::vector<PointLight> lights{{{0, 3, 0}, 2.0, 1.0}, {{0, 1, 0}, 1.0, 1.0}};
  const Material m{"m", 0.5, 0.25, 3};
  const glm::dvec3 eye{0, 10, 0};
  // ambient 0.5·0.2 = 0.1; light 1: 0.5·0.5 + 0.5·0.25 = 0.375; light 2: 0.5·0.5 + 0.5·0.25 = 0.375
  EXPECT_NEAR(intensity(m, lights, 0.2, kPoint, eye), 0.85, 1e-12);
}

TEST(Lighting, D0KeepsTheLightFiniteAtZeroDistance) {
  const PointLight light{{0, 0, 0}, 1.0, 0.5};
  const double v = diffuse_term(Material{"m", 1.0, 0, 1}, light, kPoint);
  EXPECT_TRUE(std::isfinite(v));
  EXPECT_DOUBLE_EQ(v, 2.0);  // L falls back to N: 1/(0+0.5)·1
}

}  // namespace
}  // namespace phosphor::shade
