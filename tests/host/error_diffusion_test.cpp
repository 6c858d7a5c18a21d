#include "host/quantize/error_diffusion.h"

#include <gtest/gtest.h>

#include <cmath>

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
