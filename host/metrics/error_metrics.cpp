#include "host/metrics/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "driver/error.h"

namespace phosphor::metrics {

Frame<float> displayed_intensity(const LevelFrame& levels, const LevelTable& table) {
  Frame<float> out(levels.width(), levels.height(), 1);
  for (size_t i = 0; i < levels.samples().size(); ++i) {
    out.samples()[i] = static_cast<float>(table[levels.samples()[i]]);
  }
  return out;
}

namespace {

Frame<float> saturate(const Frame<float>& f, const LevelTable& t) {
  Frame<float> out = f;
  const float lo = static_cast<float>(t.min_intensity()), hi = static_cast<float>(t.max_intensity());
  for (float& v : out.samples()) v = std::clamp(v, lo, hi);
  return out;
}

double psnr_of(double mse) {
  return mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

// A normalised Gaussian kernel of 2·radius + 1 taps.
std::vector<double> gaussian_kernel(double sigma, int radius) {
  std::vector<double> k(2 * radius + 1);
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  return k;
}

int wrapped(int i, int n) { return ((i % n) + n) % n; }

// Separable circular convolution with a (2r+1)-tap kernel, in double: rows through a
// padded copy, then columns as whole-row multiply-adds (contiguous, vectorised).
template <typename T>
Frame<double> blur(const Frame<T>& f, const std::vector<double>& k) {
  const int w = f.width(), h = f.height(), r = static_cast<int>(k.size() / 2);
  Frame<double> tmp(w, h, 1), out(w, h, 1);
  std::vector<double> padded(static_cast<size_t>(w) + 2 * r);
  for (int y = 0; y < h; ++y) {
    const T* src = f.row(y);
    for (int i = 0; i < w + 2 * r; ++i) padded[i] = src[wrapped(i - r, w)];
    double* __restrict dst = tmp.row(y);
    for (int i = 0; i <= 2 * r; ++i) {
      const double kv = k[i];
      const double* s = padded.data() + i;
      for (int x = 0; x < w; ++x) dst[x] += kv * s[x];
    }
  }
  for (int y = 0; y < h; ++y) {
    double* __restrict dst = out.row(y);
    for (int i = -r; i <= r; ++i) {
      const double* src = tmp.row(wrapped(y + i, h));
      const double kv = k[i + r];
      for (int x = 0; x < w; ++x) dst[x] += kv * src[x];
    }
  }
  return out;
}

void check_same_size(const Frame<float>& a, const Frame<float>& b, const char* what) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != 1 || b.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, std::string(what) + ": original " + std::to_string(a.width()) + "x" +
                                              std::to_string(a.height()) + " and displayed " +
                                              std::to_string(b.width()) + "x" + std::to_string(b.height()) +
                                              " must be single-channel frames of one size");
  }
}

// SSIM (Wang et al. 2004) window: 11×11 Gaussian, σ = 1.5, wrap-around edges.
constexpr double kSsimSigma = 1.5;
constexpr int kSsimRadius = 5;
const std::vector<double>& ssim_window() {
  static const std::vector<double> k = gaussian_kernel(kSsimSigma, kSsimRadius);
  return k;
}

// mean((a − b)²) over two frames of one size.
template <typename A, typename B>
double mean_squared_difference(const Frame<A>& a, const Frame<B>& b) {
  double se = 0;
  for (size_t i = 0; i < a.samples().size(); ++i) {
    const double d = static_cast<double>(a.samples()[i]) - static_cast<double>(b.samples()[i]);
    se += d * d;
  }
  return se / static_cast<double>(a.samples().size());
}

Figure bias_figure(const Frame<float>& saturated, const Frame<float>& displayed) {
  double sum = 0;
  for (size_t i = 0; i < saturated.samples().size(); ++i) {
    sum += static_cast<double>(displayed.samples()[i]) - saturated.samples()[i];
  }
  return {"tone_bias", sum / static_cast<double>(saturated.samples().size()),
          "none: whole-image mean of linear intensity"};
}

int gaussian_radius(double sigma) { return std::max(1, static_cast<int>(std::ceil(3 * sigma))); }

std::string gaussian_condition(double sigma) {
  return "gaussian blur sigma=" + std::to_string(sigma).substr(0, 4) + " px, circular boundary, linear light, peak 1";
}

}  // namespace

Figure tone_bias(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t) {
  check_same_size(original, displayed, "tone_bias");
  return bias_figure(saturate(original, t), displayed);
}

Figure gaussian_psnr(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                     double sigma) {
  check_same_size(original, displayed, "gaussian_psnr");
  const std::vector<double> k = gaussian_kernel(sigma, gaussian_radius(sigma));
  const Frame<double> a = blur(saturate(original, t), k);
  const Frame<double> b = blur(displayed, k);
  return {"gaussian_psnr_db", psnr_of(mean_squared_difference(a, b)), gaussian_condition(sigma)};
}

Figure hvs_psnr(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                const ViewingCondition& viewing) {
  check_same_size(original, displayed, "hvs_psnr");
  return FigureReference(original, t, viewing).hvs_psnr(displayed);
}

Figure ssim_hvs(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                const ViewingCondition& viewing) {
  check_same_size(original, displayed, "ssim_hvs");
  return FigureReference(original, t, viewing).ssim_hvs(displayed);
}

std::vector<Figure> all_figures(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                                const ViewingCondition& viewing) {
  check_same_size(original, displayed, "all_figures");
  return FigureReference(original, t, viewing).figures(displayed);
}

FigureReference::FigureReference(const Frame<float>& original, const LevelTable& table,
                                 const ViewingCondition& viewing, double gaussian_sigma)
    : width_(original.width()),
      height_(original.height()),
      viewing_(viewing),
      sigma_(gaussian_sigma),
      eye_(original.width(), original.height(), viewing) {
  if (original.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, "error figures: the original has " + std::to_string(original.channels()) +
                                              " channels; they compare single-channel intensity frames");
  }
  if (!(gaussian_sigma > 0.0 && gaussian_sigma <= 64.0)) {
    throw Error(ErrorCode::kInvalidInput,
                "gaussian_psnr: sigma " + std::to_string(gaussian_sigma) + " px is outside (0, 64]");
  }
  saturated_ = saturate(original, table);
  blurred_ = blur(saturated_, gaussian_kernel(sigma_, gaussian_radius(sigma_)));
  seen_ = eye_.see(saturated_);
  seen_mean_ = blur(seen_, ssim_window());
  Frame<double> squared = seen_;
  for (double& v : squared.samples()) v *= v;
  seen_sq_mean_ = blur(squared, ssim_window());
}

void FigureReference::check(const Frame<float>& displayed, const char* what) const {
  check_same_size(saturated_, displayed, what);
}

Figure FigureReference::tone_bias(const Frame<float>& displayed) const {
  check(displayed, "tone_bias");
  return bias_figure(saturated_, displayed);
}

Figure FigureReference::gaussian_psnr(const Frame<float>& displayed) const {
  check(displayed, "gaussian_psnr");
  const Frame<double> b = blur(displayed, gaussian_kernel(sigma_, gaussian_radius(sigma_)));
  return {"gaussian_psnr_db", psnr_of(mean_squared_difference(blurred_, b)), gaussian_condition(sigma_)};
}

Figure FigureReference::hvs_psnr_seen(const Frame<double>& y) const {
  return {"hvs_psnr_db", psnr_of(mean_squared_difference(seen_, y)), viewing_.describe() + ", circular boundary, peak 1"};
}

Figure FigureReference::ssim_seen(const Frame<double>& y) const {
  Frame<double> yy = y, xy = y;
  for (size_t i = 0; i < y.samples().size(); ++i) {
    yy.samples()[i] = y.samples()[i] * y.samples()[i];
    xy.samples()[i] = seen_.samples()[i] * y.samples()[i];
  }
  const Frame<double> my = blur(y, ssim_window());
  const Frame<double> myy = blur(yy, ssim_window());
  const Frame<double> mxy = blur(xy, ssim_window());
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0;
  for (size_t i = 0; i < y.samples().size(); ++i) {
    const double ux = seen_mean_.samples()[i], uy = my.samples()[i];
    const double vx = seen_sq_mean_.samples()[i] - ux * ux, vy = myy.samples()[i] - uy * uy;
    const double cxy = mxy.samples()[i] - ux * uy;
    sum += ((2 * ux * uy + c1) * (2 * cxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
  }
  return {"ssim_hvs", sum / static_cast<double>(y.samples().size()),
          viewing_.describe() + " on both images, then SSIM 11x11 Gaussian window sigma 1.5"};
}

Figure FigureReference::hvs_psnr(const Frame<float>& displayed) const {
  check(displayed, "hvs_psnr");
  return hvs_psnr_seen(eye_.see(displayed));
}

Figure FigureReference::ssim_hvs(const Frame<float>& displayed) const {
  check(displayed, "ssim_hvs");
  return ssim_seen(eye_.see(displayed));
}

std::vector<Figure> FigureReference::figures(const Frame<float>& displayed) const {
  check(displayed, "error figures");
  const Frame<double> seen = eye_.see(displayed);
  return {hvs_psnr_seen(seen), gaussian_psnr(displayed), tone_bias(displayed), ssim_seen(seen)};
}

}  // namespace phosphor::metrics
