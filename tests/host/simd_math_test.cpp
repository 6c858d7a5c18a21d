#include "host/shade/simd_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

// The lane functions take vectors by value; every call here is inlined.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade::simd {
namespace {

// Runs f on lanes holding x, x + step, ... and returns lane results one by one.
template <typename F>
void for_lanes(double from, double to, int count, F&& check) {
  for (int i = 0; i < count; i += kLanes) {
    V x;
    for (int l = 0; l < kLanes; ++l) x[l] = from + (to - from) * std::min(i + l, count - 1) / (count - 1);
    check(x);
  }
}

TEST(SimdMath, AcosDegreesMatchesLibm) {
  double worst = 0;
  for_lanes(0.0, 1.0, 20001, [&](V c) {
    const V got = acos_degrees(c);
    for (int l = 0; l < kLanes; ++l) worst = std::max(worst, std::abs(got[l] - std::acos(c[l]) * 180 / std::numbers::pi));
  });
  EXPECT_LE(worst, 1e-12) << "degrees";
  EXPECT_EQ(acos_degrees(splat(1.0))[0], 0.0);
  EXPECT_NEAR(acos_degrees(splat(0.0))[0], 90.0, 1e-13);
  EXPECT_EQ(acos_degrees(splat(1.5))[0], 0.0) << "clamped";
}

TEST(SimdMath, LogOneMinusMatchesLog1p) {
  double worst = 0;
  for (double x : {0.0, 1e-300, 1e-17, 1e-12, 3e-9, 1e-6, 0.01, 0.2, 0.29, 0.3, 0.5, 0.75, 0.999, 1 - 1e-12, 1 - 0x1p-53}) {
    const double got = log_one_minus(splat(x))[0], ref = std::log1p(-x);
    if (ref == 0.0) {
      EXPECT_EQ(got, 0.0);
      continue;
    }
    worst = std::max(worst, std::abs((got - ref) / ref));
  }
  for_lanes(0.0, 0.999, 40001, [&](V x) {
    const V got = log_one_minus(x);
    for (int l = 0; l < kLanes; ++l) {
      if (x[l] > 0) worst = std::max(worst, std::abs((got[l] - std::log1p(-x[l])) / std::log1p(-x[l])));
    }
  });
  EXPECT_LE(worst, 1e-15) << "a few ulp";
}

TEST(SimdMath, ExpOfNonPositiveMatchesLibm) {
  double worst = 0;
  for_lanes(-745.0, 0.0, 40001, [&](V e) {
    const V got = exp_nonpositive(e);
    for (int l = 0; l < kLanes; ++l) {
      const double ref = std::exp(e[l]);
      if (ref > 1e-300) worst = std::max(worst, std::abs((got[l] - ref) / ref));
      else EXPECT_LE(std::abs(got[l] - ref), 1e-300);  // subnormal results: absolute
    }
  });
  EXPECT_LE(worst, 1e-15) << "a few ulp";
  EXPECT_EQ(exp_nonpositive(splat(0.0))[0], 1.0);
  EXPECT_GT(exp_nonpositive(splat(-745.0))[0], 0.0) << "the smallest subnormal, not 0";
}

TEST(SimdMath, FresnelAtNormalAndGrazingIncidence) {
  EXPECT_NEAR(fresnel_dielectric(splat(1.0), 1.5)[0], 0.04, 1e-15);
  EXPECT_EQ(fresnel_dielectric(splat(0.0), 1.5)[0], 1.0);
  EXPECT_NEAR(fresnel_dielectric(splat(0.3), 1.0)[0], 0.0, 1e-30) << "no interface";
}

}  // namespace
}  // namespace phosphor::shade::simd
