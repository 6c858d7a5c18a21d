#include "host/shade/lighting.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace phosphor::shade {
namespace {

// Hand-computed points of the seed's model. Surface at the origin facing +y.
const SurfacePoint kPoint{{0, 0, 0}, {0, 1, 0}};

Material material(double kd, double w, double n) {
  Material m;
  m.kd = Rgb{kd};
  m.specular.constant = w;
  m.exponent = n;
  return m;
}
LightSample point(glm::dvec3 p, double ip, double d0) { return {p, false, Rgb{ip}, d0}; }

TEST(Lighting, AmbientIsKdTimesIa) {
  EXPECT_DOUBLE_EQ(ambient_term(material(0.6, 0, 1), Rgb{0.5}).r, 0.3);
}

TEST(Lighting, OneComponentPerColour) {
  Material m = material(0, 0, 1);
  m.kd = {0.5, 0.25, 1.0};
  const Rgb a = ambient_term(m, {0.2, 0.4, 0.1});
  EXPECT_DOUBLE_EQ(a.r, 0.1);
  EXPECT_DOUBLE_EQ(a.g, 0.1);
  EXPECT_DOUBLE_EQ(a.b, 0.1);
  const Rgb d = diffuse_term(m, {{0, 3, 0}, false, {2.0, 4.0, 0.0}, 1.0}, kPoint);
  // kd·Ip/(d+d0)·(N·L) per channel: 0.5·2/4, 0.25·4/4, 1·0/4
  EXPECT_DOUBLE_EQ(d.r, 0.25);
  EXPECT_DOUBLE_EQ(d.g, 0.25);
  EXPECT_DOUBLE_EQ(d.b, 0.0);
}

TEST(Lighting, DiffuseOverheadLight) {
  // d = 3, d0 = 1: I = kd·Ip/(d+d0)·(N·L) = 0.8·2/4·1 = 0.4
  EXPECT_DOUBLE_EQ(diffuse_term(material(0.8, 0, 1), point({0, 3, 0}, 2.0, 1.0), kPoint).r, 0.4);
}

TEST(Lighting, DiffuseAt60DegreesFollowsLambert) {
  // Light at distance 2 at 60° from the normal: N·L = 0.5; 1·1/(2+0)·0.5 = 0.25
  const auto l = point({2 * std::sin(std::numbers::pi / 3), 2 * std::cos(std::numbers::pi / 3), 0}, 1.0, 0.0);
  EXPECT_NEAR(diffuse_term(material(1.0, 0, 1), l, kPoint).r, 0.25, 1e-12);
}

TEST(Lighting, DirectionalLightHasNoFalloff) {
  const LightSample sun{glm::normalize(glm::dvec3{1, 1, 0}), true, Rgb{2.0}, 0.0};
  EXPECT_NEAR(diffuse_term(material(0.5, 0, 1), sun, kPoint).r, 0.5 * 2.0 * std::sqrt(0.5), 1e-12);
}

TEST(Lighting, NoLightFromBehindTheSurfaceOrAtGrazing) {
  const Material m = material(0.8, 1.0, 10);
  EXPECT_EQ(diffuse_term(m, point({0, -3, 0}, 2.0, 1.0), kPoint).r, 0.0);
  EXPECT_EQ(specular_term(m, point({0, -3, 0}, 2.0, 1.0), kPoint, {0, 5, 0}).r, 0.0);
  EXPECT_EQ(diffuse_term(m, point({3, 0, 0}, 2.0, 1.0), kPoint).r, 0.0) << "N·L = 0";
  EXPECT_EQ(specular_term(m, point({3, 0, 0}, 2.0, 1.0), kPoint, {-3, 0.001, 0}).r, 0.0);
}

TEST(Lighting, SpecularAtTheMirrorDirectionIsFull) {
  // Light at (-1,1,0), mirrored to (1,1,0): a viewer on R gets cos φ = 1.
  const Material m = material(0.0, 0.5, 20);
  EXPECT_NEAR(specular_term(m, point({-1, 1, 0}, 1.0, 0.0), kPoint, {3, 3, 0}).r, 0.5 / std::sqrt(2.0), 1e-12);
}

TEST(Lighting, SpecularFallsAsCosToTheN) {
  // Light straight above (R = +y); viewer at 30° off R: cos φ = cos 30°; Ip/(d+d0) = 1/2.
  const Material m = material(0.0, 0.8, 5);
  const glm::dvec3 eye{std::sin(std::numbers::pi / 6), std::cos(std::numbers::pi / 6), 0};
  EXPECT_NEAR(specular_term(m, point({0, 1, 0}, 1.0, 1.0), kPoint, eye).r,
              0.5 * 0.8 * std::pow(std::cos(std::numbers::pi / 6), 5), 1e-12);
}

TEST(Lighting, CompleteModelSumsTheTerms) {
  const std::vector<LightSample> lights{point({0, 3, 0}, 2.0, 1.0), point({0, 1, 0}, 1.0, 1.0)};
  const Material m = material(0.5, 0.25, 3);
  // ambient 0.5·0.2 = 0.1; light 1: 0.5·0.5 + 0.5·0.25 = 0.375; light 2: 0.5·0.5 + 0.5·0.25 = 0.375
  EXPECT_NEAR(intensity(m, lights, Rgb{0.2}, kPoint, {0, 10, 0}).r, 0.85, 1e-12);
}

TEST(Lighting, D0KeepsTheLightFiniteAtZeroDistance) {
  // d → 0 with d0 = 0.5: 1/(0 + 0.5). Exactly at the light there is no direction: no light.
  const double v = diffuse_term(material(1.0, 0, 1), point({0, 1e-300, 0}, 1.0, 0.5), kPoint).r;
  EXPECT_DOUBLE_EQ(v, 2.0);
  EXPECT_EQ(diffuse_term(material(1.0, 0, 1), point({0, 0, 0}, 1.0, 0.0), kPoint).r, 0.0);
  EXPECT_TRUE(std::isfinite(attenuation(0.0, 0.0)));
}

// cosⁿφ against a long-double reference from the same unit vectors.
TEST(Lighting, CosPowerRelativeErrorBelow1e6UpToAMillion) {
  double worst = 0;
  for (double n : {1.0, 2.0, 10.0, 40.0, 1e3, 1e4, 1e5, 1e6}) {
    for (double phi : {1e-6, 1e-5, 1e-4, 3e-4, 1e-3, 2e-3, 0.01, 0.1, 0.5, 1.2}) {
      const glm::dvec3 r{0, 1, 0};
      const glm::dvec3 v{std::sin(phi), std::cos(phi), 0};
      const long double c = (static_cast<long double>(r.x) * v.x + static_cast<long double>(r.y) * v.y) /
                            std::sqrt(static_cast<long double>(v.x) * v.x + static_cast<long double>(v.y) * v.y);
      const long double ref = std::pow(c, static_cast<long double>(n));
      const double got = cos_power(r, v, n);
      if (ref < 1e-290L) {
        EXPECT_LT(got, 1e-280) << "n=" << n << " phi=" << phi;
        continue;
      }
      const double rel = static_cast<double>(std::fabs((got - ref) / ref));
      worst = std::max(worst, rel);
      EXPECT_LE(rel, 1e-6) << "n=" << n << " phi=" << phi;
    }
  }
  EXPECT_LE(worst, 1e-9) << "the stable form is far better than the bound";
}

TEST(Lighting, CosPowerEdgeCases) {
  const glm::dvec3 r{0, 1, 0};
  EXPECT_EQ(cos_power(r, r, 0.0), 1.0);
  EXPECT_EQ(cos_power(r, r, 1e6), 1.0);
  EXPECT_EQ(cos_power(r, {1, 0, 0}, 0.0), 0.0) << "cos φ = 0: no highlight even for n = 0";
  EXPECT_EQ(cos_power(r, {0, -1, 0}, 3.0), 0.0);
}

TEST(Lighting, SpecularCurves) {
  SpecularCurve table;
  table.kind = SpecularCurve::Kind::kTable;
  table.table = {{0, 0.2}, {60, 0.4}, {90, 1.0}};
  EXPECT_NEAR(specular_w(table, 1.0), 0.2, 1e-12);
  EXPECT_NEAR(specular_w(table, std::cos(30 * std::numbers::pi / 180)), 0.3, 1e-9);
  EXPECT_NEAR(specular_w(table, std::cos(75 * std::numbers::pi / 180)), 0.7, 1e-9);
  SpecularCurve f;
  f.kind = SpecularCurve::Kind::kFresnel;
  f.ior = 1.5;
  EXPECT_NEAR(specular_w(f, 1.0), 0.04, 1e-12) << "((n-1)/(n+1))² at normal incidence";
  EXPECT_NEAR(specular_w(f, 0.0), 1.0, 1e-12) << "total reflection at grazing incidence";
  EXPECT_GT(specular_w(f, 0.2), specular_w(f, 0.8));
}

TEST(Lighting, DistributedSourcesShareTheirIntensity) {
  Light rect;
  rect.kind = Light::Kind::kRectangle;
  rect.position = {0, 5, 0};
  rect.edge_u = {2, 0, 0};
  rect.edge_v = {0, 0, 1};
  rect.intensity = Rgb{8.0};
  for (Sampling s : {Sampling::kStratified, Sampling::kHammersley}) {
    rect.sampling = s;
    rect.samples = 16;
    const auto pts = light_samples(rect);
    ASSERT_EQ(pts.size(), 16u);
    Rgb total{0.0};
    int per_quarter[4] = {0, 0, 0, 0};
    for (const LightSample& p : pts) {
      total += p.intensity;
      EXPECT_LE(std::abs(p.position.x), 1.0);
      EXPECT_LE(std::abs(p.position.z), 0.5);
      EXPECT_DOUBLE_EQ(p.position.y, 5.0);
      ++per_quarter[(p.position.x >= 0) + 2 * (p.position.z >= 0)];
    }
    EXPECT_NEAR(total.r, 8.0, 1e-12);
    for (int q : per_quarter) EXPECT_EQ(q, 4) << "stratified/low-discrepancy points fill each quarter evenly";
  }
  Light disc = rect;
  disc.kind = Light::Kind::kDisc;
  disc.radius = 0.5;
  disc.direction = {0, -1, 0};
  for (const LightSample& p : light_samples(disc)) EXPECT_LE(glm::length(p.position - disc.position), 0.5 + 1e-12);
  Light sphere = rect;
  sphere.kind = Light::Kind::kSphere;
  sphere.radius = 0.25;
  for (const LightSample& p : light_samples(sphere)) EXPECT_NEAR(glm::length(p.position - sphere.position), 0.25, 1e-12);
}

TEST(Lighting, LuminanceOfGreyIsExact) {
  EXPECT_EQ(luminance(Rgb{0.3}), 0.3);
  EXPECT_NEAR(luminance({1, 0, 0}), 0.2126, 1e-15);
}

}  // namespace
}  // namespace phosphor::shade
