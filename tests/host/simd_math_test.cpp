#include "host/shade/simd_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <numbers>
#include <vector>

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

// Relative error of a lane result against libm's, in units of the reference (exact zeros
// and infinities must match exactly).
double relative_error(double got, double ref) {
  if (ref == 0.0 || std::isinf(ref)) return got == ref ? 0.0 : 1.0;
  return std::abs((got - ref) / ref);
}

TEST(SimdMath, AcosMatchesLibmOverMinusOneToOne) {
  double worst = 0;
  for_lanes(-1.0, 1.0, 40001, [&](V c) {
    const V got = acos(c);
    for (int l = 0; l < kLanes; ++l) worst = std::max(worst, relative_error(got[l], std::acos(c[l])));
  });
  // Near ±1 and ±½ (the branch points) and tiny arguments.
  for (double c : {1.0, 1 - 0x1p-53, 1 - 1e-12, 0.9999, 0.5000000000000001, 0.5, 0.49999999999999994, 1e-300, 0.0, -0.0,
                   -1e-300, -0.49999999999999994, -0.5, -0.5000000000000001, -0.9999, -1 + 1e-12, -1 + 0x1p-53, -1.0}) {
    worst = std::max(worst, relative_error(acos(splat(c))[0], std::acos(c)));
  }
  EXPECT_LE(worst, 1e-15) << "a few ulp";
  EXPECT_EQ(acos(splat(1.0))[0], 0.0);
  EXPECT_EQ(acos(splat(-1.0))[0], std::numbers::pi);
  EXPECT_EQ(acos(splat(2.0))[0], 0.0) << "clamped";
  EXPECT_EQ(acos(splat(-2.0))[0], std::numbers::pi) << "clamped";
  EXPECT_EQ(acos(splat(-__builtin_inf()))[0], std::numbers::pi) << "clamped";
  EXPECT_TRUE(std::isnan(acos(splat(__builtin_nan("")))[0]));
}

TEST(SimdMath, AcosDegreesIsAcosInDegrees) {
  for_lanes(0.0, 1.0, 4001, [&](V c) {
    const V deg = acos_degrees(c), rad = acos(c);
    for (int l = 0; l < kLanes; ++l) EXPECT_EQ(deg[l], rad[l] * (180.0 / std::numbers::pi));
  });
  EXPECT_EQ(acos_degrees(splat(-0.5))[0], 90.0) << "clamped to [0, 1]";
  EXPECT_EQ(acos_degrees(splat(__builtin_nan("")))[0], 90.0) << "NaN counts as 0";
}

TEST(SimdMath, Atan2MatchesLibmAllAroundAndAcrossMagnitudes) {
  double worst = 0;
  auto check = [&](V y, V x) {
    const V got = atan2(y, x);
    for (int l = 0; l < kLanes; ++l) {
      const double ref = std::atan2(y[l], x[l]);
      const double e = relative_error(got[l], ref);
      worst = std::max(worst, e);
      if (e > 1e-15) ADD_FAILURE() << "atan2(" << y[l] << ", " << x[l] << ") = " << got[l] << ", libm " << ref;
    }
  };
  // Dense in angle (every octant, both sides of each fold point), at radii 1e-300..1e300.
  for (double radius : {1e-300, 1e-20, 1e-3, 1.0, 7.5, 1e20, 1e300}) {
    for_lanes(-std::numbers::pi, std::numbers::pi, 40001, [&](V angle) {
      V y, x;
      for (int l = 0; l < kLanes; ++l) y[l] = radius * std::sin(angle[l]), x[l] = radius * std::cos(angle[l]);
      check(y, x);
    });
  }
  // Ratios near the fold (tan π/8) and near 1, and very unequal magnitudes.
  for (double t : {0.41421356237309503, 0.41421356237309506, 0.4142135623730951, 0.9999999999999999, 1.0, 1.0000000000000002,
                   1e-300, 1e-17, 1e17, 1e300}) {
    for (double sy : {1.0, -1.0}) {
      for (double sx : {1.0, -1.0}) check(splat(sy * t), splat(sx * 1.0));
    }
  }
  EXPECT_LE(worst, 1e-15) << "a few ulp";
}

TEST(SimdMath, Atan2SpecialValuesAreLibms) {
  auto all = [](double x) { return V{x, x, x, x}; };  // splat() adds to +0, which turns −0 into +0
  const double inf = __builtin_inf(), nan = __builtin_nan("");
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-310, -1e-310, 1e308, -1e308, inf, -inf, nan};
  for (double y : values) {
    for (double x : values) {
      const double got = atan2(all(y), all(x))[0], ref = std::atan2(y, x);
      if (std::isnan(ref)) {
        EXPECT_TRUE(std::isnan(got)) << y << ", " << x;
        continue;
      }
      EXPECT_LE(relative_error(got, ref), 1e-15) << y << ", " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(ref)) << y << ", " << x;
    }
  }
  EXPECT_EQ(atan2(all(0.0), all(-0.0))[0], std::numbers::pi);
  EXPECT_TRUE(std::signbit(atan2(all(-0.0), all(0.0))[0]));
  EXPECT_EQ(atan2(splat(1.0), splat(0.0))[0], std::numbers::pi / 2);
}

TEST(SimdMath, DotAndCrossAreGlmsBitForBit) {
  const glm::dvec3 a{0.1, -2.7, 3.3}, b{-1.3e-3, 0.77, 5.1};
  const V va[3] = {splat(a.x), splat(a.y), splat(a.z)}, vb[3] = {splat(b.x), splat(b.y), splat(b.z)};
  EXPECT_EQ(dot(va, vb)[0], glm::dot(a, b));
  V c[3];
  cross(va, vb, c);
  const glm::dvec3 ref = glm::cross(a, b);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(c[k][0], ref[k]);
}

TEST(SimdMath, UnitOrFallsBackOutsideTheSafeRange) {
  V v[3] = {V{3.0, 0.0, 1e200, 1e-160}, V{4.0, 0.0, 0.0, 0.0}, V{0.0, 0.0, 0.0, 0.0}};
  const V fallback[3] = {splat(0.0), splat(0.0), splat(1.0)};
  unit_or(v, fallback);
  EXPECT_DOUBLE_EQ(v[0][0], 0.6);
  EXPECT_DOUBLE_EQ(v[1][0], 0.8);
  for (int l = 1; l < kLanes; ++l) {  // zero, |v|² overflowing, |v|² below 1e-300
    EXPECT_EQ(v[0][l], 0.0) << l;
    EXPECT_EQ(v[2][l], 1.0) << l;
  }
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

TEST(SimdMath, FloorMatchesLibmBitForBit) {
  const double big = 0x1p52, inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs = {0.0, -0.0, 0.3, -0.3, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 2.5, -2.5, 0.99999999999999989,
                            -0.99999999999999989, 1e-310, -1e-310, 0x1p51 + 0.5, -0x1p51 - 0.5, big - 0.5, -big + 0.5,
                            big, -big, big + 1, 1e300, -1e300, inf, -inf};
  for (int i = -2000; i <= 2000; ++i) xs.push_back(i * 0.37 + 1e-3 * (i % 7));
  for (double x : xs) {
    V lanes;  // not splat(x), which adds x to +0 (and so turns −0 into +0)
    for (int l = 0; l < kLanes; ++l) lanes[l] = x;
    const double got = vfloor(lanes)[kLanes - 1], ref = std::floor(x);
    EXPECT_EQ(std::bit_cast<uint64_t>(got), std::bit_cast<uint64_t>(ref)) << x;
  }
  EXPECT_TRUE(std::isnan(vfloor(splat(std::numeric_limits<double>::quiet_NaN()))[0]));
  const V mixed{-0.25, 3.75, -7.0, 1e20};
  const V got = vfloor(mixed);
  for (int l = 0; l < kLanes; ++l) EXPECT_EQ(got[l], std::floor(mixed[l])) << "lane " << l;
}

TEST(SimdMath, FresnelAtNormalAndGrazingIncidence) {
  EXPECT_NEAR(fresnel_dielectric(splat(1.0), 1.5)[0], 0.04, 1e-15);
  EXPECT_EQ(fresnel_dielectric(splat(0.0), 1.5)[0], 1.0);
  EXPECT_NEAR(fresnel_dielectric(splat(0.3), 1.0)[0], 0.0, 1e-30) << "no interface";
  // The common-denominator form against the textbook ½(r_s² + r_p²).
  double worst = 0;
  for (double ior : {1.0, 1.2, 1.5, 2.2, 4.0, 10.0}) {
    for_lanes(0.0, 1.0, 4001, [&](V c) {
      const V got = fresnel_dielectric(c, ior);
      for (int l = 0; l < kLanes; ++l) {
        const double ct = std::sqrt(1 - (1 - c[l] * c[l]) / (ior * ior));
        const double rs = (c[l] - ior * ct) / (c[l] + ior * ct), rp = (ct - ior * c[l]) / (ct + ior * c[l]);
        const double ref = c[l] == 0 ? 1.0 : 0.5 * (rs * rs + rp * rp);
        worst = std::max(worst, std::abs(got[l] - ref));
        EXPECT_TRUE(got[l] >= 0 && got[l] <= 1) << c[l] << " " << ior;
      }
    });
  }
  EXPECT_LE(worst, 1e-14);
}

}  // namespace
}  // namespace phosphor::shade::simd
