// The discrete Fourier transform of any length, for filters specified in the frequency
// domain (the eye's transfer function): a filter applied on the DFT grid is exactly a
// circular convolution over the whole frame, with no truncated kernel.
#pragma once

#include <complex>
#include <vector>

namespace phosphor::metrics {

// A forward and inverse DFT of one length n ≥ 1: radix-2 for powers of two, Bluestein's
// chirp-z (through a power-of-two transform) otherwise. forward() computes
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
  void transform(std::complex<double>* data, int stride, bool inverse) const;
  void radix2(std::complex<double>* a, bool inverse) const;

  int n_ = 0;
  int m_ = 0;                                  // the power-of-two length computed in
  std::vector<std::complex<double>> twiddle_;  // e^{-2πi k/m}, k < m/2
  std::vector<int> bit_reverse_;               // index permutation of the radix-2 pass
  std::vector<std::complex<double>> chirp_;    // Bluestein: e^{-πi k²/n}, k < n
  std::vector<std::complex<double>> chirp_spectrum_;  // forward DFT (length m) of conj(chirp) wrapped
};

// The signed DFT frequency of bin k of n, in cycles per sample: k/n for k ≤ n/2, else
// (k − n)/n (numpy's fftfreq; the Nyquist bin of an even n is ±½, the same radius).
double dft_frequency(int k, int n);

}  // namespace phosphor::metrics
