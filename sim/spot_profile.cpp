#include "sim/spot_profile.h"

#include <cmath>
#include <vector>

#include "driver/error.h"

namespace phosphor::sim {

namespace {

int kernel_radius(double sigma) { return static_cast<int>(std::ceil(4.0 * sigma)) + 1; }

// One axis of a flat field of luminance 1, averaged over the samples of one pitch:
// (1/scale)·Σ_s Σ_n exp(−d²/2σ²). Dividing by it makes the sampled picture conserve light.
double flat_field_mean(double sigma, int scale) {
  double sum = 0;
  const int r = kernel_radius(sigma) + 1;
  for (int s = 0; s < scale; ++s) {
    const double pos = (s + 0.5) / scale - 0.5;  // offset from a pixel centre
    for (int n = -r; n <= r; ++n) sum += std::exp(-(pos - n) * (pos - n) / (2.0 * sigma * sigma));
  }
  return sum / scale;
}

struct Tap {
  int pixel;
  float weight;
};

// For each picture sample along an axis of `pixels` device pixels: the pixels it sees.
std::vector<std::vector<Tap>> axis_taps(int pixels, int scale, double sigma) {
  const int r = kernel_radius(sigma);
  const double norm = 1.0 / flat_field_mean(sigma, scale);
  std::vector<std::vector<Tap>> taps(static_cast<size_t>(pixels) * scale);
  for (size_t s = 0; s < taps.size(); ++s) {
    const double pos = (s + 0.5) / scale;  // in pitches
    const int centre = static_cast<int>(std::floor(pos));
    for (int i = centre - r; i <= centre + r; ++i) {
      if (i < 0 || i >= pixels) continue;
      const double d = pos - (i + 0.5);
      const double w = std::exp(-d * d / (2.0 * sigma * sigma)) * norm;
      if (w > 1e-7) taps[s].push_back({i, static_cast<float>(w)});
    }
  }
  return taps;
}

}  // namespace

double spot_peak(double sigma, int scale) {
  const double m = flat_field_mean(sigma, scale);
  return 1.0 / (m * m);
}

Frame<float> spread_spots(const Frame<float>& lum, int scale, double sigma) {
  if (!(sigma > 0.0) || sigma > 8.0 || scale < 1) {
    throw Error(ErrorCode::kInvalidInput, "spot sigma must be in (0, 8] pixel pitches and scale >= 1");
  }
  const int w = lum.width(), h = lum.height();
  const auto xt = axis_taps(w, scale, sigma);
  const auto yt = axis_taps(h, scale, sigma);
  // Separable: along x for every device row, then along y.
  Frame<float> rows(w * scale, h, 1);
  for (int y = 0; y < h; ++y) {
    const float* src = lum.row(y);
    float* dst = rows.row(y);
    for (size_t s = 0; s < xt.size(); ++s) {
      float acc = 0;
      for (const Tap& t : xt[s]) acc += t.weight * src[t.pixel];
      dst[s] = acc;
    }
  }
  Frame<float> out(w * scale, h * scale, 1);
  for (size_t s = 0; s < yt.size(); ++s) {
    float* dst = out.row(static_cast<int>(s));
    for (const Tap& t : yt[s]) {
      const float* src = rows.row(t.pixel);
      for (int x = 0; x < w * scale; ++x) dst[x] += t.weight * src[x];
    }
  }
  return out;
}

}  // namespace phosphor::sim
