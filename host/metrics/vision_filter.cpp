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
    : along_x_(width), along_y_(height), gain_(static_cast<size_t>(height) * (width / 2 + 1)) {
  const double beta = nasanen_beta(v);
  const int half = width / 2 + 1;
  for (int ky = 0; ky < height; ++ky) {
    const double fy = dft_frequency(ky, height);
    for (int kx = 0; kx < half; ++kx) {
      const double fx = dft_frequency(kx, width);
      gain_[static_cast<size_t>(ky) * half + kx] = std::exp(-std::sqrt(fx * fx + fy * fy) / beta);
    }
  }
}

template <typename T>
Frame<double> EyeFilter::apply(const Frame<T>& f) const {
  using Complex = std::complex<double>;
  const int w = width(), h = height();
  if (f.width() != w || f.height() != h || f.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, "eye filter of " + std::to_string(w) + "x" + std::to_string(h) +
                                              " given a " + std::to_string(f.width()) + "x" +
                                              std::to_string(f.height()) + "x" + std::to_string(f.channels()) +
                                              " frame; it filters single-channel frames of its own size");
  }
  // The frame is real, so its spectrum is Hermitian: two rows go through one complex
  // transform (a + ib), and only the columns kx = 0 … w/2 are filtered.
  const int half = w / 2 + 1;
  std::vector<Complex> spectrum(static_cast<size_t>(h) * half), row(w);
  for (int y = 0; y < h; y += 2) {
    const bool pair = y + 1 < h;
    for (int x = 0; x < w; ++x) row[x] = Complex(f.at(x, y), pair ? static_cast<double>(f.at(x, y + 1)) : 0.0);
    along_x_.forward(row.data());
    Complex* a = spectrum.data() + static_cast<size_t>(y) * half;
    Complex* b = pair ? a + half : nullptr;
    for (int k = 0; k < half; ++k) {
      const Complex z = row[k], zc = std::conj(row[(w - k) % w]);
      a[k] = 0.5 * (z + zc);
      if (pair) b[k] = Complex(0.0, -0.5) * (z - zc);
    }
  }
  std::vector<Complex> column(h);
  for (int kx = 0; kx < half; ++kx) {
    for (int y = 0; y < h; ++y) column[y] = spectrum[static_cast<size_t>(y) * half + kx];
    along_y_.forward(column.data());
    for (int y = 0; y < h; ++y) column[y] *= gain_[static_cast<size_t>(y) * half + kx];
    along_y_.inverse(column.data());
    for (int y = 0; y < h; ++y) spectrum[static_cast<size_t>(y) * half + kx] = column[y];
  }
  Frame<double> out(w, h, 1);
  for (int y = 0; y < h; y += 2) {
    const bool pair = y + 1 < h;
    const Complex* a = spectrum.data() + static_cast<size_t>(y) * half;
    const Complex* b = pair ? a + half : nullptr;
    for (int k = 0; k < w; ++k) {
      const bool mirrored = k >= half;
      const Complex ak = mirrored ? std::conj(a[w - k]) : a[k];
      const Complex bk = pair ? (mirrored ? std::conj(b[w - k]) : b[k]) : Complex(0.0, 0.0);
      row[k] = ak + Complex(0.0, 1.0) * bk;
    }
    along_x_.inverse(row.data());
    // H is real and even, so real rows stay real: what is left is rounding.
    for (int x = 0; x < w; ++x) {
      out.at(x, y) = row[x].real();
      if (pair) out.at(x, y + 1) = row[x].imag();
    }
  }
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
