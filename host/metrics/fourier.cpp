#include "host/metrics/fourier.h"

#include <cmath>
#include <string>

#include "driver/error.h"

namespace phosphor::metrics {

namespace {
constexpr double kPi = 3.14159265358979323846;
using Complex = std::complex<double>;

// n's prime factors if all are ≤ 7 (4s taken first: a radix-4 stage costs less than two
// radix-2 stages), else empty.
std::vector<int> smooth_radices(int n) {
  std::vector<int> radices;
  for (int p : {4, 2, 3, 5, 7}) {
    while (n % p == 0) {
      radices.push_back(p);
      n /= p;
    }
  }
  if (n != 1) radices.clear();
  return radices;
}

bool is_smooth(int n) { return n == 1 || !smooth_radices(n).empty(); }

// The product without std::complex's inf/NaN recovery (a libgcc call per product): the
// operands here are finite samples and unit roots.
inline Complex mul(Complex a, Complex b) {
  return Complex(a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real());
}
}  // namespace

Dft::Smooth::Smooth(int length) : n(length), radices(smooth_radices(length)), twiddle(length) {
  for (int t = 0; t < n; ++t) twiddle[t] = std::polar(1.0, -2.0 * kPi * t / n);
}

// Decimation in time: the length-len DFT of in[0], in[s], in[2s], … is p interleaved DFTs of
// length m = len/p (the subsequences starting at in[q·s], q < p, with stride p·s). Output
// k + r·m is Σ_q W^{qk}·sub_q[k]·e^{∓2πi qr/p} with W = e^{∓2πi/len}: a twiddle, then a
// p-point DFT per column k.
void Dft::Smooth::stage(const Complex* in, int stride, Complex* out, int len, int twiddle_step,
                        const int* radix, bool inverse) const {
  if (len == 1) {
    out[0] = in[0];
    return;
  }
  const int p = *radix, m = len / p;
  if (m == 1) {  // the last radix: its sub-transforms are single samples
    for (int q = 0; q < p; ++q) out[q] = in[static_cast<size_t>(q) * stride];
  } else {
    for (int q = 0; q < p; ++q) {
      stage(in + static_cast<size_t>(q) * stride, stride * p, out + static_cast<size_t>(q) * m, m,
            twiddle_step * p, radix + 1, inverse);
    }
  }
  const auto root = [&](int t) { return inverse ? std::conj(twiddle[t]) : twiddle[t]; };  // t < n
  const Complex minus_i = inverse ? Complex(0.0, 1.0) : Complex(0.0, -1.0);            // e^{∓2πi/4}
  const int small_step = n / p;  // twiddle[small_step·t] = e^{-2πi t/p}
  Complex c[7];
  for (int k = 0; k < m; ++k) {
    c[0] = out[k];
    for (int q = 1; q < p; ++q) c[q] = mul(out[q * m + k], root(q * k * twiddle_step));
    switch (p) {
      case 2:
        out[k] = c[0] + c[1];
        out[k + m] = c[0] - c[1];
        break;
      case 4: {
        const Complex s02 = c[0] + c[2], d02 = c[0] - c[2], s13 = c[1] + c[3], d13 = mul(c[1] - c[3], minus_i);
        out[k] = s02 + s13;
        out[k + m] = d02 + d13;
        out[k + 2 * m] = s02 - s13;
        out[k + 3 * m] = d02 - d13;
        break;
      }
      default:
        for (int r = 0; r < p; ++r) {
          Complex sum = c[0];
          for (int q = 1; q < p; ++q) sum += mul(c[q], root(q * r % p * small_step));
          out[k + r * m] = sum;
        }
    }
  }
}

void Dft::Smooth::run(const Complex* in, int stride, Complex* out, bool inverse) const {
  stage(in, stride, out, n, 1, radices.data(), inverse);
}

Dft::Dft(int n) : n_(n), direct_(1) {
  if (n < 1 || n > (1 << 24)) {
    throw Error(ErrorCode::kInvalidInput, "DFT length " + std::to_string(n) + " is outside [1, 2^24]");
  }
  if (is_smooth(n)) {
    direct_ = Smooth(n);
    return;
  }
  // Bluestein: jk = (j² + k² − (k − j)²)/2 turns the length-n DFT into a convolution with
  // the chirp e^{+πi t²/n}, computed as a cyclic convolution of length m ≥ 2n − 1. k² is
  // reduced mod 2n before the angle is taken so large k keep their precision.
  bluestein_ = true;
  int m = 1;
  while (m < 2 * n - 1) m <<= 1;
  direct_ = Smooth(m);
  chirp_.resize(n);
  for (int k = 0; k < n; ++k) {
    const long long k2 = static_cast<long long>(k) * k % (2LL * n);
    chirp_[k] = std::polar(1.0, -kPi * static_cast<double>(k2) / n);
  }
  std::vector<Complex> wrapped(m, Complex(0.0, 0.0));
  wrapped[0] = std::conj(chirp_[0]);
  for (int k = 1; k < n; ++k) wrapped[k] = wrapped[m - k] = std::conj(chirp_[k]);
  chirp_spectrum_.resize(m);
  direct_.run(wrapped.data(), 1, chirp_spectrum_.data(), false);
}

void Dft::transform(Complex* data, int stride, bool inverse) const {
  const int m = direct_.n;
  // Per thread, so that a shared plan stays immutable and rows allocate nothing.
  thread_local std::vector<Complex> work, spectrum;
  work.assign(m, Complex(0.0, 0.0));
  spectrum.resize(m);
  if (!bluestein_) {
    direct_.run(data, stride, spectrum.data(), inverse);
    const double scale = inverse ? 1.0 / n_ : 1.0;
    for (int i = 0; i < n_; ++i) data[static_cast<size_t>(i) * stride] = spectrum[i] * scale;
    return;
  }
  // The inverse DFT is the conjugate of the forward DFT of the conjugate, over n.
  for (int i = 0; i < n_; ++i) {
    const Complex x = data[static_cast<size_t>(i) * stride];
    work[i] = mul(inverse ? std::conj(x) : x, chirp_[i]);
  }
  direct_.run(work.data(), 1, spectrum.data(), false);
  for (int i = 0; i < m; ++i) spectrum[i] = mul(spectrum[i], chirp_spectrum_[i]);
  direct_.run(spectrum.data(), 1, work.data(), true);
  const double scale = 1.0 / m;
  for (int k = 0; k < n_; ++k) {
    const Complex y = mul(work[k] * scale, chirp_[k]);
    data[static_cast<size_t>(k) * stride] = inverse ? std::conj(y) / static_cast<double>(n_) : y;
  }
}

void Dft::forward(Complex* data, int stride) const { transform(data, stride, false); }
void Dft::inverse(Complex* data, int stride) const { transform(data, stride, true); }

double dft_frequency(int k, int n) { return (k <= n / 2 ? k : k - n) / static_cast<double>(n); }

}  // namespace phosphor::metrics
