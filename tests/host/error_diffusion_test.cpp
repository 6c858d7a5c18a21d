#include "host/quantize/error_diffusion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace phosphor::quantize {
namespace {

const DiffusionKernel kAllKernels[] = {
    DiffusionKernel::kFloydSteinberg, DiffusionKernel::kJarvisJudiceNinke, DiffusionKernel::kStucki,
    DiffusionKernel::kBurkes,         DiffusionKernel::kSierra3,           DiffusionKernel::kSierra2,
    DiffusionKernel::kSierraLite,     DiffusionKernel::kAtkinson,
};

double displayed_mean(const LevelFrame& f, const LevelTable& t) {
  double sum = 0;
  for (uint8_t s : f.samples()) sum += t[s];
  return sum / static_cast<double>(f.samples().size());
}

// A smooth test image: a diagonal ramp with a sine ripple, within [0, 1].
Frame<float> ramp(int w, int h) {
  Frame<float> f(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      f.at(x, y) = static_cast<float>(0.5 * (x + y) / (w + h) + 0.25 + 0.2 * std::sin(x * 0.3) * std::cos(y * 0.2));
    }
  }
  return f;
}


// error_diffusion()'s arithmetic written out pixel by pixel, the plain way: the oracle
// for its fast paths (rows interleaved in one pass, wavefront threads, compare-count and
// table level decisions). 16.16 fixed point, weights in 1/1024, the rounding remainder
// to the right neighbour, error headed past a side onto the edge pixel of its row, the
// same-row error that runs past the end onto the last pixel's neighbour below.
LevelFrame reference_diffusion(const Frame<float>& in, const LevelTable& t, DiffusionKernel k, Scan scan) {
  const KernelInfo info = kernel_info(k);
  const int w = in.width(), h = in.height(), count = t.levels();
  std::vector<int32_t> level(count);
  for (int i = 0; i < count; ++i) level[i] = static_cast<int32_t>(std::lround(t[i] * 65536));
  int total = 0;
  for (const DiffusionTap& tap : info.taps) total += tap.weight;
  auto fixed_weight = [&](int weight) { return (weight * 1024 + info.divisor / 2) / info.divisor; };
  const float lo = static_cast<float>(level.front()) / 65536, hi = static_cast<float>(level.back()) / 65536;
  std::vector<int64_t> error(static_cast<size_t>(w) * (h + 2), 0);
  auto owed = [&](int x, int y) -> int64_t& { return error[static_cast<size_t>(y) * w + x]; };
  LevelFrame out(w, h, 1);
  for (int y = 0; y < h; ++y) {
    const int dir = scan == Scan::kSerpentine && (y & 1) ? -1 : 1;
    for (int p = 0; p < w; ++p) {
      const int x = dir > 0 ? p : w - 1 - p;
      const int32_t u = static_cast<int32_t>(std::clamp(in.at(x, y), lo, hi) * 65536 + 0.5f) +
                        static_cast<int32_t>(owed(x, y));
      // Nearest level in linear light; a tie takes the upper level unless the two are equal.
      const int64_t c = std::clamp(u, 0, 65536);
      int q = 0;
      while (q + 1 < count &&
             (2 * c > level[q] + level[q + 1] || (2 * c == level[q] + level[q + 1] && level[q + 1] > level[q]))) {
        ++q;
      }
      out.at(x, y) = static_cast<uint8_t>(q);
      const int32_t e = u - level[q];
      std::vector<int32_t> share(info.taps.size());
      int32_t given = 0;
      for (size_t i = 1; i < info.taps.size(); ++i) given += share[i] = (e * fixed_weight(info.taps[i].weight)) >> 10;
      share[0] = (info.preserves_mean ? e : (e * fixed_weight(total)) >> 10) - given;
      for (size_t i = 0; i < info.taps.size(); ++i) {
        const int tx = x + info.taps[i].dx * dir, ty = y + info.taps[i].dy;
        if (info.taps[i].dy == 0 && (tx < 0 || tx >= w)) owed(dir > 0 ? w - 1 : 0, y + 1) += share[i];
        else owed(std::clamp(tx, 0, w - 1), ty) += share[i];
      }
    }
  }
  return out;
}

Frame<float> noise(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.1f, 1.1f);  // some of it saturates
  Frame<float> f(w, h, 1);
  for (float& v : f.samples()) v = u(rng);
  return f;
}

LevelTable gamma_levels(int count, double gamma) {
  std::vector<double> v(count);
  for (int k = 0; k < count; ++k) v[k] = std::pow(static_cast<double>(k) / (count - 1), gamma);
  return LevelTable::from_table(v);
}

TEST(ErrorDiffusion, KernelWeightsAreThePublishedOnes) {
  const KernelInfo fs = kernel_info(DiffusionKernel::kFloydSteinberg);
  ASSERT_EQ(fs.taps.size(), 4u);
  EXPECT_EQ(fs.divisor, 16);
  EXPECT_EQ(fs.taps[0].weight, 7);
  int sum = 0;
  for (DiffusionKernel k : kAllKernels) {
    const KernelInfo info = kernel_info(k);
    sum = 0;
    for (const auto& t : info.taps) sum += t.weight;
    if (k == DiffusionKernel::kAtkinson) {
      EXPECT_EQ(sum * 4, info.divisor * 3) << info.name;
      EXPECT_FALSE(info.preserves_mean);
    } else {
      EXPECT_EQ(sum, info.divisor) << info.name;
      EXPECT_TRUE(info.preserves_mean);
    }
  }
}

TEST(ErrorDiffusion, FlatFieldsKeepTheirMeanInLinearLight) {
  const LevelTable tables[] = {LevelTable::linear(2), LevelTable::from_table({0.0, 0.05, 0.3, 1.0}),
                               LevelTable::logarithmic(16, 0.01)};
  for (DiffusionKernel k : kAllKernels) {
    if (k == DiffusionKernel::kAtkinson) continue;  // by design it drops 1/4 of the error
    for (const LevelTable& t : tables) {
      for (Scan scan : {Scan::kRaster, Scan::kSerpentine}) {
        for (float v : {0.02f, 0.13f, 0.5f, 0.77f}) {
          DiffusionOptions o;
          o.kernel = k;
          o.scan = scan;
          // Tall and narrow: the only loss is the error the last rows still owe, at most
          // half a step per column, so the mean is within step/(2·rows) (+ edge losses).
          const LevelFrame f = error_diffusion(Frame<float>(32, 1024, 1, v), t, o);
          EXPECT_NEAR(displayed_mean(f, t), v, 1.5e-3)
              << kernel_info(k).name << " levels=" << t.levels() << " v=" << v;
        }
      }
    }
  }
}

TEST(ErrorDiffusion, OutputIsIdenticalForEveryThreadCount) {
  const Frame<float> image = ramp(301, 67);
  for (DiffusionKernel k : kAllKernels) {
    for (const LevelTable& t : {LevelTable::linear(2), LevelTable::from_table({0.0, 0.1, 0.35, 1.0})}) {
      DiffusionOptions o;
      o.kernel = k;
      const LevelFrame one = error_diffusion(image, t, o);
      for (int threads : {2, 3, 8}) {
        o.threads = threads;
        EXPECT_EQ(error_diffusion(image, t, o), one) << kernel_info(k).name << " threads=" << threads;
      }
    }
  }
}

TEST(ErrorDiffusion, FastPathsEqualThePlainReferenceArithmetic) {
  // Level counts that take every decision path (two levels, up to 4 and up to 8 by
  // compared thresholds, the table beyond), spaced unevenly; γ = 2.2 with 256 levels has
  // levels closer than 2^-16, which meet in fixed point.
  const LevelTable tables[] = {LevelTable::linear(2),       LevelTable::from_table({0.05, 0.7}),
                               LevelTable::from_table({0.0, 0.2, 1.0}), LevelTable::from_table({0.0, 0.05, 0.3, 1.0}),
                               gamma_levels(7, 2.2),        LevelTable::logarithmic(16, 0.01),
                               LevelTable::linear(256),     gamma_levels(256, 2.2)};
  // Widths below, at and across the lag between interleaved rows and the wavefront's
  // chunk (64 pixels up to 256 wide, a quarter row beyond: 1101 → 275, not a power of
  // two); odd heights leave a row outside the two-row passes.
  const int sizes[][2] = {{1, 5}, {2, 3}, {3, 4}, {7, 9}, {150, 11}, {1101, 7}};
  uint32_t seed = 1;
  for (DiffusionKernel k : kAllKernels) {
    for (const LevelTable& t : tables) {
      for (const auto& size : sizes) {
        const Frame<float> image = noise(size[0], size[1], seed++);
        for (Scan scan : {Scan::kRaster, Scan::kSerpentine}) {
          const LevelFrame expected = reference_diffusion(image, t, k, scan);
          for (int threads : {1, 2, 3}) {
            if (scan == Scan::kSerpentine && threads > 1) continue;
            DiffusionOptions o;
            o.kernel = k;
            o.scan = scan;
            o.threads = threads;
            ASSERT_EQ(error_diffusion(image, t, o), expected)
                << kernel_info(k).name << " levels=" << t.levels() << " " << size[0] << "x" << size[1]
                << (scan == Scan::kSerpentine ? " serpentine" : " raster") << " threads=" << threads;
          }
        }
      }
    }
  }
}

TEST(ErrorDiffusion, SaturatedBlackAndWhiteCarryNoRunawayError) {
  // Left half far below black, right half far above white: every pixel must be exactly
  // black or white, right up to the edge between them, on every kernel.
  Frame<float> f(64, 32, 1);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) f.at(x, y) = x < 32 ? -5.0f : 9.0f;
  }
  const LevelTable t = LevelTable::from_table({0.02, 0.2, 0.6, 1.0});
  for (DiffusionKernel k : kAllKernels) {
    for (Scan scan : {Scan::kRaster, Scan::kSerpentine}) {
      DiffusionOptions o;
      o.kernel = k;
      o.scan = scan;
      const LevelFrame out = error_diffusion(f, t, o);
      for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 64; ++x) ASSERT_EQ(out.at(x, y), x < 32 ? 0 : 3) << kernel_info(k).name;
      }
    }
  }
}

TEST(ErrorDiffusion, ExactLevelsAreReproducedWithoutNoise) {
  const LevelTable t = LevelTable::from_table({0.0, 0.1, 0.35, 1.0});
  for (int k = 0; k < 4; ++k) {
    const LevelFrame out = error_diffusion(Frame<float>(40, 10, 1, static_cast<float>(t[k])), t, {});
    for (uint8_t s : out.samples()) ASSERT_EQ(s, k);
  }
}

TEST(ErrorDiffusion, FloydSteinbergDitherPatternOnHalfGreyIsACheckerboard) {
  const LevelFrame out = error_diffusion(Frame<float>(16, 16, 1, 0.5f), LevelTable::linear(2), {});
  int on = 0;
  for (uint8_t s : out.samples()) on += s;
  EXPECT_EQ(on, 128);
  for (int y = 1; y < 16; ++y) {
    for (int x = 1; x < 16; ++x) EXPECT_NE(out.at(x, y), out.at(x - 1, y)) << x << "," << y;
  }
}

}  // namespace
}  // namespace phosphor::quantize
