#include "host/metrics/vision_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver/error.h"

namespace phosphor::metrics {

namespace {
constexpr double kNasanenC = 0.525, kNasanenD = 3.91;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::string ViewingCondition::describe() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "Nasanen HVS, S = %.0f (dpi x inches), L = %.0f cd/m^2, linear light", scale,
                luminance);
  return buf;
}

Psf nasanen_psf(const ViewingCondition& v) {
  if (!(v.scale >= 100.0 && v.scale <= 100000.0) || !(v.luminance > 1.0 && v.luminance < 1e5)) {
    throw Error(ErrorCode::kInvalidInput, "viewing condition S = " + std::to_string(v.scale) + ", L = " +
                                              std::to_string(v.luminance) +
                                              " is outside S in [100, 100000], L in (1, 1e5) cd/m^2");
  }
  const double beta = (kNasanenC * std::log(v.luminance) + kNasanenD) * 180.0 / (kPi * v.scale);
  const double a = 1.0 / (2.0 * kPi * beta);
  Psf psf;
  psf.radius = std::clamp(static_cast<int>(std::lround(5.0 * a)), 1, 64);
  const int r = psf.radius, side = 2 * r + 1;
  psf.weights.resize(static_cast<size_t>(side) * side);
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const double w = a / (2.0 * kPi) * std::pow(a * a + dx * dx + dy * dy, -1.5);
      psf.weights[(dy + r) * side + dx + r] = static_cast<float>(w);
    }
  }
  return psf;
}

Frame<float> filter(const Frame<float>& f, const Psf& psf) {
  const int w = f.width(), h = f.height(), r = psf.radius, side = 2 * r + 1;
  Frame<float> out(w, h, 1);
  if (w == 0 || h == 0) return out;
  // Each source row once, wrapped by r on both sides, so the inner loop runs over
  // contiguous memory with no modulo and vectorises.
  std::vector<float> padded(static_cast<size_t>(h) * (w + 2 * r));
  const size_t stride = static_cast<size_t>(w) + 2 * r;
  for (int y = 0; y < h; ++y) {
    float* dst = padded.data() + y * stride;
    const float* src = f.row(y);
    for (int i = 0; i < w + 2 * r; ++i) dst[i] = src[((i - r) % w + w) % w];
  }
  for (int y = 0; y < h; ++y) {
    float* o = out.row(y);
    for (int ky = 0; ky < side; ++ky) {
      const int sy = ((y + ky - r) % h + h) % h;
      const float* src = padded.data() + sy * stride;
      for (int kx = 0; kx < side; ++kx) {
        const float k = psf.weights[ky * side + kx];
        const float* s = src + kx;
        for (int x = 0; x < w; ++x) o[x] += k * s[x];
      }
    }
  }
  return out;
}

}  // namespace phosphor::metrics
