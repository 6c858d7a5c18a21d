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

namespace {

// β of the model in cycles/pixel: exp(-f/β) is H at f cycles/pixel.
double nasanen_beta(const ViewingCondition& v) {
  if (!(v.scale >= 100.0 && v.scale <= 100000.0) || !(v.luminance > 1.0 && v.luminance < 1e5)) {
    throw Error(ErrorCode::kInvalidInput, "viewing condition S = " + std::to_string(v.scale) + ", L = " +
                                              std::to_string(v.luminance) +
                                              " is outside S in [100, 100000], L in (1, 1e5) cd/m^2");
  }
  return (kNasanenC * std::log(v.luminance) + kNasanenD) * 180.0 / (kPi * v.scale);
}

}  // namespace

double nasanen_transfer(double cycles_per_pixel, const ViewingCondition& v) {
  return std::exp(-std::abs(cycles_per_pixel) / nasanen_beta(v));
}

EyeFilter::EyeFilter(int width, int height, const ViewingCondition& v)
    : along_x_(width), along_y_(height), gain_(static_cast<size_t>(width) * height) {
  const double beta = nasanen_beta(v);
  for (int ky = 0; ky < height; ++ky) {
    const double fy = dft_frequency(ky, height);
    for (int kx = 0; kx < width; ++kx) {
      const double fx = dft_frequency(kx, width);
      gain_[static_cast<size_t>(ky) * width + kx] = std::exp(-std::sqrt(fx * fx + fy * fy) / beta);
    }
  }
}

template <typename T>
Frame<double> EyeFilter::apply(const Frame<T>& f) const {
  const int w = width(), h = height();
  if (f.width() != w || f.height() != h || f.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, "eye filter of " + std::to_string(w) + "x" + std::to_string(h) +
                                              " given a " + std::to_string(f.width()) + "x" +
                                              std::to_string(f.height()) + "x" + std::to_string(f.channels()) +
                                              " frame; it filters single-channel frames of its own size");
  }
  std::vector<std::complex<double>> spectrum(f.samples().begin(), f.samples().end());
  for (int y = 0; y < h; ++y) along_x_.forward(spectrum.data() + static_cast<size_t>(y) * w);
  for (int x = 0; x < w; ++x) along_y_.forward(spectrum.data() + x, w);
  for (size_t i = 0; i < spectrum.size(); ++i) spectrum[i] *= gain_[i];
  for (int x = 0; x < w; ++x) along_y_.inverse(spectrum.data() + x, w);
  for (int y = 0; y < h; ++y) along_x_.inverse(spectrum.data() + static_cast<size_t>(y) * w);
  Frame<double> out(w, h, 1);
  // H is real and even, so a real frame stays real: the imaginary parts are rounding.
  for (size_t i = 0; i < spectrum.size(); ++i) out.samples()[i] = spectrum[i].real();
  return out;
}

Frame<double> EyeFilter::see(const Frame<float>& f) const { return apply(f); }
Frame<double> EyeFilter::see(const Frame<double>& f) const { return apply(f); }

Psf nasanen_psf(const ViewingCondition& v) {
  const double a = 1.0 / (2.0 * kPi * nasanen_beta(v));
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

}  // namespace phosphor::metrics
