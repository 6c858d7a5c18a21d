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

// Separable Gaussian, edges clamped.
Frame<float> blur(const Frame<float>& f, double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> k(2 * r + 1);
  double sum = 0;
  for (int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  const int w = f.width(), h = f.height();
  Frame<float> tmp(w, h, 1), out(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int i = -r; i <= r; ++i) acc += k[i + r] * f.at(std::clamp(x + i, 0, w - 1), y);
      tmp.at(x, y) = static_cast<float>(acc);
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int i = -r; i <= r; ++i) acc += k[i + r] * tmp.at(x, std::clamp(y + i, 0, h - 1));
      out.at(x, y) = static_cast<float>(acc);
    }
  }
  return out;
}
}  // namespace

Figure tone_bias(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t) {
  const Frame<float> o = saturate(original, t);
  double sum = 0;
  for (size_t i = 0; i < o.samples().size(); ++i) sum += displayed.samples()[i] - o.samples()[i];
  return {"tone_bias", sum / static_cast<double>(o.samples().size()),
          "none: whole-image mean of linear intensity"};
}

Figure gaussian_psnr(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                     double sigma) {
  const Frame<float> a = blur(saturate(original, t), sigma);
  const Frame<float> b = blur(displayed, sigma);
  double se = 0;
  for (size_t i = 0; i < a.samples().size(); ++i) {
    const double d = a.samples()[i] - b.samples()[i];
    se += d * d;
  }
  const double mse = se / static_cast<double>(a.samples().size());
  const double psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return {"gaussian_psnr_db", psnr,
          "gaussian blur sigma=" + std::to_string(sigma).substr(0, 4) + " px, linear light, peak 1"};
}

namespace {
double psnr_of(double mse) {
  return mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
}

// Separable Gaussian with wrap-around edges (for SSIM's window).
Frame<float> blur_circular(const Frame<float>& f, double sigma, int radius) {
  std::vector<float> k(2 * radius + 1);
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[i + radius] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (float& v : k) v = static_cast<float>(v / sum);
  const int w = f.width(), h = f.height();
  Frame<float> tmp(w, h, 1), out(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float acc = 0;
      for (int i = -radius; i <= radius; ++i) acc += k[i + radius] * f.at(((x + i) % w + w) % w, y);
      tmp.at(x, y) = acc;
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int i = -radius; i <= radius; ++i) {
      const float* src = tmp.row(((y + i) % h + h) % h);
      float* dst = out.row(y);
      const float kv = k[i + radius];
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
}  // namespace

Figure hvs_psnr(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                const ViewingCondition& viewing) {
  check_same_size(original, displayed, "hvs_psnr");
  Frame<float> diff = saturate(original, t);
  for (size_t i = 0; i < diff.samples().size(); ++i) diff.samples()[i] -= displayed.samples()[i];
  const Frame<float> seen = filter(diff, nasanen_psf(viewing));
  double se = 0;
  for (float v : seen.samples()) se += static_cast<double>(v) * v;
  return {"hvs_psnr_db", psnr_of(se / static_cast<double>(seen.samples().size())),
          viewing.describe() + ", circular boundary, peak 1"};
}

Figure ssim_hvs(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                const ViewingCondition& viewing) {
  check_same_size(original, displayed, "ssim_hvs");
  const Psf psf = nasanen_psf(viewing);
  const Frame<float> x = filter(saturate(original, t), psf);
  const Frame<float> y = filter(displayed, psf);
  Frame<float> xx = x, yy = y, xy = x;
  for (size_t i = 0; i < x.samples().size(); ++i) {
    xx.samples()[i] = x.samples()[i] * x.samples()[i];
    yy.samples()[i] = y.samples()[i] * y.samples()[i];
    xy.samples()[i] = x.samples()[i] * y.samples()[i];
  }
  const double sigma = 1.5;
  const int radius = 5;  // the 11×11 window
  const Frame<float> mx = blur_circular(x, sigma, radius), my = blur_circular(y, sigma, radius);
  const Frame<float> mxx = blur_circular(xx, sigma, radius), myy = blur_circular(yy, sigma, radius),
                     mxy = blur_circular(xy, sigma, radius);
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0;
  for (size_t i = 0; i < x.samples().size(); ++i) {
    const double ux = mx.samples()[i], uy = my.samples()[i];
    const double vx = mxx.samples()[i] - ux * ux, vy = myy.samples()[i] - uy * uy;
    const double cxy = mxy.samples()[i] - ux * uy;
    sum += ((2 * ux * uy + c1) * (2 * cxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
  }
  return {"ssim_hvs", sum / static_cast<double>(x.samples().size()),
          viewing.describe() + " on both images, then SSIM 11x11 Gaussian window sigma 1.5"};
}

std::vector<Figure> all_figures(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& t,
                                const ViewingCondition& viewing) {
  return {hvs_psnr(original, displayed, t, viewing), gaussian_psnr(original, displayed, t, 1.0),
          tone_bias(original, displayed, t), ssim_hvs(original, displayed, t, viewing)};
}

}  // namespace phosphor::metrics
