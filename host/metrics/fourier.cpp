#include "host/metrics/fourier.h"

#include <cmath>
#include <string>

#include "driver/error.h"

namespace phosphor::metrics {

namespace {
constexpr double kPi = 3.14159265358979323846;
using Complex = std::complex<double>;
}  // namespace

Dft::Dft(int n) : n_(n) {
  if (n < 1 || n > (1 << 24)) {
    throw Error(ErrorCode::kInvalidInput, "DFT length " + std::to_string(n) + " is outside [1, 2^24]");
  }
  const bool power_of_two = (n & (n - 1)) == 0;
  m_ = 1;
  while (m_ < (power_of_two ? n : 2 * n - 1)) m_ <<= 1;
  twiddle_.resize(m_ / 2);
  for (int k = 0; k < m_ / 2; ++k) twiddle_[k] = std::polar(1.0, -2.0 * kPi * k / m_);
  bit_reverse_.resize(m_);
  int bits = 0;
  while ((1 << bits) < m_) ++bits;
  for (int i = 0; i < m_; ++i) {
    int r = 0;
    for (int b = 0; b < bits; ++b) r |= ((i >> b) & 1) << (bits - 1 - b);
    bit_reverse_[i] = r;
  }
  if (power_of_two) return;
  // Bluestein: jk = (j² + k² − (k − j)²)/2 turns the length-n DFT into a convolution with
  // the chirp e^{+πi t²/n}, computed as a cyclic convolution of length m ≥ 2n − 1. k² is
  // reduced mod 2n before the angle is taken so large k keep their precision.
  chirp_.resize(n);
  for (int k = 0; k < n; ++k) {
    const long long k2 = static_cast<long long>(k) * k % (2LL * n);
    chirp_[k] = std::polar(1.0, -kPi * static_cast<double>(k2) / n);
  }
  chirp_spectrum_.assign(m_, Complex(0.0, 0.0));
  chirp_spectrum_[0] = std::conj(chirp_[0]);
  for (int k = 1; k < n; ++k) chirp_spectrum_[k] = chirp_spectrum_[m_ - k] = std::conj(chirp_[k]);
  radix2(chirp_spectrum_.data(), false);
}

void Dft::radix2(Complex* a, bool inverse) const {
  for (int i = 0; i < m_; ++i) {
    if (i < bit_reverse_[i]) std::swap(a[i], a[bit_reverse_[i]]);
  }
  for (int len = 2; len <= m_; len <<= 1) {
    const int half = len / 2, step = m_ / len;
    for (int start = 0; start < m_; start += len) {
      for (int j = 0; j < half; ++j) {
        const Complex w = inverse ? std::conj(twiddle_[j * step]) : twiddle_[j * step];
        const Complex u = a[start + j], v = a[start + j + half] * w;
        a[start + j] = u + v;
        a[start + j + half] = u - v;
      }
    }
  }
}

void Dft::transform(Complex* data, int stride, bool inverse) const {
  std::vector<Complex> work(m_, Complex(0.0, 0.0));
  if (chirp_.empty()) {
    for (int i = 0; i < n_; ++i) work[i] = data[static_cast<size_t>(i) * stride];
    radix2(work.data(), inverse);
    const double scale = inverse ? 1.0 / n_ : 1.0;
    for (int i = 0; i < n_; ++i) data[static_cast<size_t>(i) * stride] = work[i] * scale;
    return;
  }
  // The inverse DFT is the conjugate of the forward DFT of the conjugate, over n.
  for (int i = 0; i < n_; ++i) {
    const Complex x = data[static_cast<size_t>(i) * stride];
    work[i] = (inverse ? std::conj(x) : x) * chirp_[i];
  }
  radix2(work.data(), false);
  for (int i = 0; i < m_; ++i) work[i] *= chirp_spectrum_[i];
  radix2(work.data(), true);
  const double scale = 1.0 / m_;
  for (int k = 0; k < n_; ++k) {
    const Complex y = work[k] * scale * chirp_[k];
    data[static_cast<size_t>(k) * stride] = inverse ? std::conj(y) / static_cast<double>(n_) : y;
  }
}

void Dft::forward(Complex* data, int stride) const { transform(data, stride, false); }
void Dft::inverse(Complex* data, int stride) const { transform(data, stride, true); }

double dft_frequency(int k, int n) { return (k <= n / 2 ? k : k - n) / static_cast<double>(n); }

}  // namespace phosphor::metrics
