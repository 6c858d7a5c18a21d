#include "host/metrics/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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

}  // namespace phosphor::metrics
