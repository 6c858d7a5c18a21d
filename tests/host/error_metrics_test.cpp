#include "host/metrics/error_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "driver/error.h"

namespace phosphor::metrics {
namespace {

TEST(Metrics, ToneBiasIsMeanLinearError) {
  Frame<float> original(2, 1, 1, 0.25f);
  Frame<float> shown(2, 1, 1);
  shown.at(1, 0) = 1.0f;
  EXPECT_DOUBLE_EQ(tone_bias(original, shown, LevelTable::linear(2)).value, 0.25);
}

TEST(Metrics, GaussianPsnrOfAPerfectCopyIsInfinite) {
  Frame<float> a(8, 8, 1, 0.5f);
  EXPECT_TRUE(std::isinf(gaussian_psnr(a, a, LevelTable::linear(2)).value));
}

TEST(Metrics, GaussianPsnrSeesThroughAFineCheckerboard) {
  // A 50% checkerboard blurred by sigma = 1 px is nearly flat 0.5: high PSNR against 0.5.
  Frame<float> flat(16, 16, 1, 0.5f), checker(16, 16, 1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) checker.at(x, y) = static_cast<float>((x + y) % 2);
  const double psnr = gaussian_psnr(flat, checker, LevelTable::linear(2)).value;
  EXPECT_GT(psnr, 30.0);
  Frame<float> black(16, 16, 1, 0.0f);
  EXPECT_LT(gaussian_psnr(flat, black, LevelTable::linear(2)).value, 7.0);
}

TEST(Metrics, DisplayedIntensityLooksUpTheTable) {
  LevelFrame l(2, 1, 1);
  l.at(1, 0) = 2;
  const Frame<float> d = displayed_intensity(l, LevelTable::logarithmic(3, 0.01));
  EXPECT_FLOAT_EQ(d.at(0, 0), 0.01f);
  EXPECT_FLOAT_EQ(d.at(1, 0), 1.0f);
}


// The figures written out the slow, obvious way in double precision: the DFT and the 2-D
// sums by their definitions, no symmetry, no caching. FigureReference must agree with them to rounding.
struct Direct {
  static std::vector<double> saturated(const Frame<float>& f, const LevelTable& t) {
    std::vector<double> out;
    for (float v : f.samples()) out.push_back(std::clamp<double>(v, t.min_intensity(), t.max_intensity()));
    return out;
  }
  static int wrap(int i, int n) { return ((i % n) + n) % n; }
  // The Näsänen filter on the DFT grid: the transform by its definition (each axis in
  // turn), times H(f) = exp(-|f|/β), and back.
  static void dft_axis(std::vector<std::complex<double>>& f, int w, int h, bool along_x, double sign) {
    const int n = along_x ? w : h, lines = along_x ? h : w;
    for (int line = 0; line < lines; ++line) {
      std::vector<std::complex<double>> in(n), out(n);
      for (int i = 0; i < n; ++i) in[i] = along_x ? f[line * w + i] : f[i * w + line];
      for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) out[k] += in[j] * std::polar(1.0, sign * 2 * M_PI * ((j * k) % n) / n);
      for (int i = 0; i < n; ++i) (along_x ? f[line * w + i] : f[i * w + line]) = out[i] / (sign > 0 ? double(n) : 1.0);
    }
  }
  static std::vector<double> eye_filter(const std::vector<double>& f, int w, int h) {
    const double beta = (0.525 * std::log(11.0) + 3.91) * 180.0 / (M_PI * 3000.0);
    std::vector<std::complex<double>> c(f.begin(), f.end());
    dft_axis(c, w, h, true, -1);
    dft_axis(c, w, h, false, -1);
    for (int ky = 0; ky < h; ++ky)
      for (int kx = 0; kx < w; ++kx) {
        const double fx = (kx <= w / 2 ? kx : kx - w) / double(w), fy = (ky <= h / 2 ? ky : ky - h) / double(h);
        c[ky * w + kx] *= std::exp(-std::sqrt(fx * fx + fy * fy) / beta);
      }
    dft_axis(c, w, h, false, +1);
    dft_axis(c, w, h, true, +1);
    std::vector<double> out(f.size());
    for (size_t i = 0; i < f.size(); ++i) out[i] = c[i].real();
    return out;
  }
  static std::vector<double> gauss2d(const std::vector<double>& f, int w, int h, double sigma, int r, bool wraps) {
    std::vector<double> k(2 * r + 1);
    double sum = 0;
    for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& v : k) v /= sum;
    auto at = [&](int x, int y) {
      x = wraps ? wrap(x, w) : std::clamp(x, 0, w - 1);
      y = wraps ? wrap(y, h) : std::clamp(y, 0, h - 1);
      return f[y * w + x];
    };
    std::vector<double> out(f.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double acc = 0;
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) acc += k[dx + r] * k[dy + r] * at(x + dx, y + dy);
        out[y * w + x] = acc;
      }
    return out;
  }
  static double psnr(const std::vector<double>& a, const std::vector<double>& b) {
    double se = 0;
    for (size_t i = 0; i < a.size(); ++i) se += (a[i] - b[i]) * (a[i] - b[i]);
    return 10 * std::log10(a.size() / se);
  }
  static std::vector<double> of(const Frame<float>& f) { return {f.samples().begin(), f.samples().end()}; }

  // hvs_psnr_db, gaussian_psnr_db, tone_bias, ssim_hvs
  static std::vector<double> figures(const Frame<float>& o, const Frame<float>& d, const LevelTable& t) {
    const int w = o.width(), h = o.height();
    const std::vector<double> so = saturated(o, t), sd = of(d);
    std::vector<double> diff(so.size());
    for (size_t i = 0; i < so.size(); ++i) diff[i] = so[i] - sd[i];
    const std::vector<double> seen_diff = eye_filter(diff, w, h), zero(so.size(), 0.0);
    double bias = 0;
    for (size_t i = 0; i < so.size(); ++i) bias += sd[i] - so[i];
    const std::vector<double> x = eye_filter(so, w, h), y = eye_filter(sd, w, h);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (size_t i = 0; i < x.size(); ++i) xx[i] = x[i] * x[i], yy[i] = y[i] * y[i], xy[i] = x[i] * y[i];
    const auto mx = gauss2d(x, w, h, 1.5, 5, true), my = gauss2d(y, w, h, 1.5, 5, true);
    const auto mxx = gauss2d(xx, w, h, 1.5, 5, true), myy = gauss2d(yy, w, h, 1.5, 5, true),
               mxy = gauss2d(xy, w, h, 1.5, 5, true);
    double ssim = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double vx = mxx[i] - mx[i] * mx[i], vy = myy[i] - my[i] * my[i], cxy = mxy[i] - mx[i] * my[i];
      ssim += ((2 * mx[i] * my[i] + 1e-4) * (2 * cxy + 9e-4)) / ((mx[i] * mx[i] + my[i] * my[i] + 1e-4) * (vx + vy + 9e-4));
    }
    return {psnr(seen_diff, zero), psnr(gauss2d(so, w, h, 1.0, 3, true), gauss2d(sd, w, h, 1.0, 3, true)),
            bias / so.size(), ssim / so.size()};
  }
};

// A smooth picture with detail and highlights past the display's range, and a
// deterministic two-level halftone of it.
void picture(int w, int h, Frame<float>& original, Frame<float>& halftone) {
  original = Frame<float>(w, h, 1);
  halftone = Frame<float>(w, h, 1);
  uint32_t state = 12345;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = 0.5f + 0.45f * std::sin(0.21f * x) * std::cos(0.13f * y) + (x == y ? 0.7f : 0.0f);
      original.at(x, y) = v;
      state = state * 1664525u + 1013904223u;
      halftone.at(x, y) = v > (state >> 8) / 16777216.0f ? 1.0f : 0.0f;
    }
}

TEST(FigureReference, AgreesWithTheDirectDoublePrecisionSumsToRounding) {
  const LevelTable t = LevelTable::linear(2);
  for (auto [w, h] : {std::pair{96, 72}, std::pair{5, 3}, std::pair{1, 40}}) {
    Frame<float> o, d;
    picture(w, h, o, d);
    const std::vector<double> want = Direct::figures(o, d, t);
    const std::vector<Figure> got = FigureReference(o, t).figures(d);
    ASSERT_EQ(got.size(), 4u);
    EXPECT_EQ(got[0].name, "hvs_psnr_db");
    // The bound the report's figures are held to (1e-6 dB), with room to spare.
    EXPECT_NEAR(got[0].value, want[0], 1e-9) << w << "x" << h;
    EXPECT_NEAR(got[1].value, want[1], 1e-9) << w << "x" << h;
    EXPECT_NEAR(got[2].value, want[2], 1e-12) << w << "x" << h;
    EXPECT_NEAR(got[3].value, want[3], 1e-10) << w << "x" << h;
  }
}

TEST(FigureReference, OneReferenceServesManyFramesAsTheSingleCallsDo) {
  const LevelTable t = LevelTable::linear(2);
  Frame<float> o, d;
  picture(64, 48, o, d);
  const Frame<float> black(64, 48, 1, 0.0f);
  const FigureReference ref(o, t);
  for (const Frame<float>* shown : std::vector<const Frame<float>*>{&d, &black, &d}) {
    const std::vector<Figure> once = all_figures(o, *shown, t);
    const std::vector<Figure> shared = ref.figures(*shown);
    for (size_t i = 0; i < once.size(); ++i) {
      EXPECT_EQ(shared[i].name, once[i].name);
      EXPECT_DOUBLE_EQ(shared[i].value, once[i].value) << once[i].name;
      EXPECT_EQ(shared[i].viewing_condition, once[i].viewing_condition);
    }
    EXPECT_DOUBLE_EQ(ref.hvs_psnr(*shown).value, hvs_psnr(o, *shown, t).value);
    EXPECT_DOUBLE_EQ(ref.ssim_hvs(*shown).value, ssim_hvs(o, *shown, t).value);
    EXPECT_DOUBLE_EQ(ref.gaussian_psnr(*shown).value, gaussian_psnr(o, *shown, t).value);
  }
  EXPECT_THROW(ref.figures(Frame<float>(63, 48, 1)), Error);
}

}  // namespace
}  // namespace phosphor::metrics
