#include "host/metrics/vision_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driver/error.h"
#include "host/metrics/error_metrics.h"

namespace phosphor::metrics {
namespace {

TEST(VisionFilter, NasanenPsfAtS3000IsTheSampledModelOnSeventeenSquare) {
  const Psf psf = nasanen_psf({});
  EXPECT_EQ(psf.radius, 8);
  // H(0) = 1 scaling, truncated: 83 % of the mass lies within 8 px.
  EXPECT_NEAR(psf.sum(), 0.8321, 1e-3);
  // p(r) ∝ (a² + r²)^(-3/2) with a = 1/(2πβ), β = (0.525 ln 11 + 3.91)·180/(π·3000).
  const double beta = (0.525 * std::log(11.0) + 3.91) * 180.0 / (M_PI * 3000.0);
  const double a = 1.0 / (2 * M_PI * beta);
  EXPECT_NEAR(a, 1.61, 0.01);
  EXPECT_NEAR(psf.at(0, 0) / psf.at(1, 0), std::pow((a * a + 1) / (a * a), 1.5), 1e-4);
  EXPECT_NEAR(psf.at(0, 0), a / (2 * M_PI) * std::pow(a * a, -1.5), 1e-6);
  EXPECT_FLOAT_EQ(psf.at(3, -2), psf.at(-2, 3));
  // A closer viewer (smaller S) sees a narrower blur.
  EXPECT_LT(nasanen_psf({1000.0}).radius, psf.radius);
  EXPECT_THROW(nasanen_psf({-5.0}), Error);
}

TEST(VisionFilter, TheEyeFilterSeesAFlatFieldUnchangedAndScalesACosineByH) {
  // H(f) = exp(-f/β), β = (0.525 ln 11 + 3.91)·180/(π·3000) = 0.098719 cycles/px.
  EXPECT_NEAR(nasanen_transfer(0.0, {}), 1.0, 1e-15);
  EXPECT_NEAR(nasanen_transfer(0.125, {}), 0.281894, 1e-6);  // exp(-0.125/0.098719), by hand
  const EyeFilter eye(24, 20);  // neither side a power of two
  const Frame<double> flat = eye.see(Frame<float>(24, 20, 1, 0.3f));
  for (double v : flat.samples()) EXPECT_NEAR(v, 0.3, 1e-7);
  // cos(2π(3x/24 + 2y/20)) lies on one DFT bin pair, radius √((1/8)² + (1/10)²) = 0.160078.
  Frame<double> wave(24, 20, 1);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 24; ++x) wave.at(x, y) = std::cos(2 * M_PI * (3.0 * x / 24 + 2.0 * y / 20));
  const Frame<double> seen = eye.see(wave);
  const double gain = 0.197590;  // exp(-0.160078/0.098719), by hand
  for (size_t i = 0; i < seen.samples().size(); ++i) EXPECT_NEAR(seen.samples()[i], gain * wave.samples()[i], 1e-6);
  EXPECT_THROW(eye.see(Frame<float>(20, 24, 1)), Error);
}

TEST(VisionFilter, TheEyeFilterSpreadsADotSymmetricallyAndWraps) {
  const EyeFilter eye(21, 12);
  Frame<float> dot(21, 12, 1, 0.0f);
  dot.at(0, 0) = 1.0f;
  const Frame<double> seen = eye.see(dot);
  EXPECT_NEAR(seen.at(20, 0), seen.at(1, 0), 1e-12);  // wrapped neighbour
  EXPECT_NEAR(seen.at(0, 11), seen.at(0, 1), 1e-12);
  EXPECT_GT(seen.at(0, 0), seen.at(1, 0));
  EXPECT_GT(seen.at(1, 0), seen.at(2, 0));
  double sum = 0;
  for (double v : seen.samples()) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);  // H(0) = 1: the eye keeps the dot's light
}

TEST(ErrorFigures, HvsPsnrOfAUniformOffsetIsExact) {
  const LevelTable t = LevelTable::linear(2);
  const Frame<float> a(32, 32, 1, 0.5f), b(32, 32, 1, 0.4f);
  // A flat 0.1 error is seen whole (H(0) = 1): 10·log10(1/0.01) = 20 dB.
  EXPECT_NEAR(hvs_psnr(a, b, t).value, 20.0, 1e-5);
  EXPECT_TRUE(std::isinf(hvs_psnr(a, a, t).value));
  EXPECT_NE(hvs_psnr(a, b, t).viewing_condition.find("S = 3000"), std::string::npos);
}

TEST(ErrorFigures, HvsPsnrOfACosineErrorIsTheHandComputedFigure) {
  // Error 0.2·cos(2π·4x/32): seen as 0.2·H(1/8)·cos, mean square 0.04·H²/2 with
  // H(1/8) = 0.281894, so HVS-PSNR = 10·log10(2/(0.04·0.281894²)) = 27.988 dB.
  const LevelTable t = LevelTable::linear(2);
  Frame<float> original(32, 32, 1, 0.5f), shown(32, 32, 1);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) shown.at(x, y) = 0.5f - 0.2f * static_cast<float>(std::cos(2 * M_PI * 4 * x / 32));
  EXPECT_NEAR(hvs_psnr(original, shown, t).value, 27.988, 1e-3);
}

TEST(ErrorFigures, TheEyeBlursAFineCheckerboardToGrey) {
  const LevelTable t = LevelTable::linear(2);
  Frame<float> checker(64, 64, 1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) checker.at(x, y) = static_cast<float>((x + y) % 2);
  }
  const Frame<float> grey(64, 64, 1, 0.5f);
  Frame<float> coarse(64, 64, 1);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) coarse.at(x, y) = static_cast<float>((x / 8 + y / 8) % 2);
  }
  const double fine = hvs_psnr(grey, checker, t).value, blocky = hvs_psnr(grey, coarse, t).value;
  EXPECT_GT(fine, 30.0);
  EXPECT_LT(blocky, fine - 15.0);
  EXPECT_GT(ssim_hvs(grey, checker, t).value, ssim_hvs(grey, coarse, t).value);
  EXPECT_NEAR(ssim_hvs(coarse, coarse, t).value, 1.0, 1e-6);
}

TEST(ErrorFigures, AllFiguresDeclareTheirViewingCondition) {
  const LevelTable t = LevelTable::linear(4);
  const auto figures = all_figures(Frame<float>(16, 16, 1, 0.2f), Frame<float>(16, 16, 1, 1.0f / 3), t);
  ASSERT_EQ(figures.size(), 4u);
  EXPECT_EQ(figures[0].name, "hvs_psnr_db");
  EXPECT_EQ(figures[3].name, "ssim_hvs");
  for (const auto& f : figures) EXPECT_FALSE(f.viewing_condition.empty()) << f.name;
  EXPECT_THROW(hvs_psnr(Frame<float>(4, 4, 1), Frame<float>(5, 4, 1), t), Error);
}

}  // namespace
}  // namespace phosphor::metrics
