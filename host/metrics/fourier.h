// The discrete Fourier transform of any length, for filters specified in the frequency
// domain (the eye's transfer function): a filter applied on the DFT grid is exactly a
// circular convolution over the whole frame, with no truncated kernel.
#pragma once

#include <complex>
#include <vector>

namespace phosphor::metrics {

// A forward and inverse DFT of one length n ≥ 1: mixed-radix Cooley–Tukey when n has no
// prime factor above 7 (frame sizes such as 640 and 480), Bluestein's chirp-z (through a
// power-of-two transform) otherwise. forward() computes
// X_k = Σ_j x_j e^{-2πi jk/n}; inverse() computes x_j = (1/n) Σ_k X_k e^{+2πi jk/n}, so
// inverse(forward(x)) == x to rounding. Plans are immutable and may be shared.
class Dft {
 public:
  explicit Dft(int n);
  int size() const { return n_; }
  // In place; `data` must hold size() values (contiguous, or every `stride`-th).
  void forward(std::complex<double>* data, int stride = 1) const;
  void inverse(std::complex<double>* data, int stride = 1) const;

 private:
  // A length whose prime factors are all ≤ 7, transformed by Cooley–Tukey.
  struct Smooth {
    explicit Smooth(int n);
    // out[k] = Σ_j in[j·stride] e^{∓2πi jk/n}; `out` is contiguous and distinct from `in`.
    void run(const std::complex<double>* in, int stride, std::complex<double>* out, bool inverse) const;
    void stage(const std::complex<double>* in, int stride, std::complex<double>* out, int n, int twiddle_step,
               const int* radix, bool inverse) const;
    int n = 0;
    std::vector<int> radices;                   // n's factors, 4s first, then 2, 3, 5, 7
    std::vector<std::complex<double>> twiddle;  // e^{-2πi t/n}, t < n
  };

  void transform(std::complex<double>* data, int stride, bool inverse) const;

  int n_ = 0;
  Smooth direct_;   // length n when n is smooth, else the power-of-two length m ≥ 2n − 1
  bool bluestein_ = false;
  std::vector<std::complex<double>> chirp_;           // Bluestein: e^{-πi k²/n}, k < n
  std::vector<std::complex<double>> chirp_spectrum_;  // forward DFT (length m) of conj(chirp) wrapped
};

// The signed DFT frequency of bin k of n, in cycles per sample: k/n for k ≤ n/2, else
// (k − n)/n (numpy's fftfreq; the Nyquist bin of an even n is ±½, the same radius).
double dft_frequency(int k, int n);

}  // namespace phosphor::metrics
