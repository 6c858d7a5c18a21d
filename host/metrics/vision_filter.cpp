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

namespace {

void check_symmetric(const Psf& psf) {
  const int r = psf.radius;
  if (r < 0 || psf.weights.size() != static_cast<size_t>(2 * r + 1) * (2 * r + 1)) {
    throw Error(ErrorCode::kInvalidInput, "PSF of radius " + std::to_string(r) + " has " +
                                              std::to_string(psf.weights.size()) + " weights, not (2r+1)^2");
  }
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (psf.at(dx, dy) != psf.at(-dx, dy) || psf.at(dx, dy) != psf.at(dx, -dy)) {
        throw Error(ErrorCode::kInvalidInput, "PSF is not symmetric at (" + std::to_string(dx) + ", " +
                                                  std::to_string(dy) + "); filter_exact needs p(dx, dy) = "
                                                  "p(-dx, dy) = p(dx, -dy), as nasanen_psf gives");
      }
    }
  }
}

// The multiply-adds, over rows already wrapped by r on both sides (`stride` = w + 2r):
// out(x, y) = Σ_{ky,kx ≥ 0} k(kx, ky)·(the up to four taps at ±kx, ±ky). `k` holds the
// (r+1)² weights of one quadrant, row-major by ky. Built for AVX2+FMA too and picked at
// load time where the CPU has it (the sums then round differently, within 1e-15 relative).
__attribute__((target_clones("arch=haswell", "default")))
void convolve_quadrant(const double* padded, size_t stride, int w, int h, int r, const double* k, double* out) {
  std::vector<double> rows(stride);
  for (int y = 0; y < h; ++y) {
    double* __restrict o = out + static_cast<size_t>(y) * w;
    for (int ky = 0; ky <= r; ++ky) {
      const double* a = padded + static_cast<size_t>((y + ky) % h) * stride;
      const double* b = padded + static_cast<size_t>(((y - ky) % h + h) % h) * stride;
      double* __restrict s = rows.data();
      if (ky == 0) {
        for (size_t i = 0; i < stride; ++i) s[i] = a[i];
      } else {
        for (size_t i = 0; i < stride; ++i) s[i] = a[i] + b[i];
      }
      const double* kr = k + static_cast<size_t>(ky) * (r + 1);
      const double* c = s + r;
      for (int x = 0; x < w; ++x) o[x] += kr[0] * c[x];
      for (int kx = 1; kx <= r; ++kx) {
        const double kv = kr[kx];
        const double* right = c + kx;
        const double* left = c - kx;
        for (int x = 0; x < w; ++x) o[x] += kv * (right[x] + left[x]);
      }
    }
  }
}

template <typename T>
Frame<double> convolve_symmetric(const Frame<T>& f, const Psf& psf) {
  check_symmetric(psf);
  const int w = f.width(), h = f.height(), r = psf.radius;
  Frame<double> out(w, h, 1);
  if (w == 0 || h == 0) return out;
  // Each source row once, wrapped by r on both sides, so the inner loops run over
  // contiguous memory with no modulo and vectorise.
  const size_t stride = static_cast<size_t>(w) + 2 * r;
  std::vector<double> padded(static_cast<size_t>(h) * stride);
  for (int y = 0; y < h; ++y) {
    double* dst = padded.data() + y * stride;
    const T* src = f.row(y);
    for (int i = 0; i < w + 2 * r; ++i) dst[i] = src[((i - r) % w + w) % w];
  }
  std::vector<double> quadrant;
  for (int ky = 0; ky <= r; ++ky) {
    for (int kx = 0; kx <= r; ++kx) quadrant.push_back(psf.at(kx, ky));
  }
  convolve_quadrant(padded.data(), stride, w, h, r, quadrant.data(), out.samples().data());
  return out;
}

}  // namespace

Frame<double> filter_exact(const Frame<float>& f, const Psf& psf) { return convolve_symmetric(f, psf); }
Frame<double> filter_exact(const Frame<double>& f, const Psf& psf) { return convolve_symmetric(f, psf); }

Frame<float> filter(const Frame<float>& f, const Psf& psf) {
  const Frame<double> seen = filter_exact(f, psf);
  Frame<float> out(f.width(), f.height(), 1);
  for (size_t i = 0; i < out.samples().size(); ++i) out.samples()[i] = static_cast<float>(seen.samples()[i]);
  return out;
}

}  // namespace phosphor::metrics
