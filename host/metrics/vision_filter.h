// The eye as a low-pass filter: Näsänen's exponential contrast-sensitivity model
// (H(f) = exp(-f / (c·ln L + d)), c = 0.525, d = 3.91, L = 11 cd/m² average luminance;
// Näsänen 1984, as used for DBS by Kim & Allebach 2002), turned into a point-spread
// function on the device pixel grid for a declared viewing condition.
#pragma once

#include <string>
#include <vector>

#include "driver/frame.h"
#include "host/metrics/fourier.h"

namespace phosphor::metrics {

// Where the eye is: S = R·D, device resolution R in dots per inch times viewing distance
// D in inches. 3000 is 300 dpi at 10 inches (print); a 100 ppi monitor at 20 in is 2000.
struct ViewingCondition {
  double scale = 3000.0;
  double luminance = 11.0;  // cd/m², the model's average luminance L
  std::string describe() const;
};

// The eye's filter as the metrics apply it: H(f) = exp(-f̃ / (c·ln L + d)) normalised to
// H(0) = 1, f̃ = f·S·π/180 cycles/degree for f in cycles/pixel, multiplied onto the frame's
// discrete Fourier transform. That is a circular convolution over the whole frame with the
// exact periodic PSF: no truncation, a flat field is seen unchanged, and a cosine of k
// cycles across the frame is scaled by exactly H(k/width). This is the reference's
// definition (halftoning.md §2.3), which its baselines and the goals were measured
// with (its per-image figures for camera and moon agree to the printed 0.1 dB).
double nasanen_transfer(double cycles_per_pixel, const ViewingCondition& viewing);

class EyeFilter {
 public:
  // Throws Error(kInvalidInput) for a bad viewing condition or an empty size.
  EyeFilter(int width, int height, const ViewingCondition& viewing = {});
  int width() const { return along_x_.size(); }
  int height() const { return along_y_.size(); }
  // What the eye sees of a single-channel frame of this filter's size, in double precision.
  Frame<double> see(const Frame<float>& frame) const;
  Frame<double> see(const Frame<double>& frame) const;

 private:
  template <typename T>
  Frame<double> apply(const Frame<T>& frame) const;

  Dft along_x_, along_y_;      // lengths width and height
  std::vector<double> gain_;   // H at the bins kx = 0 … width/2 (the rest mirror them), row-major
};

// The spatial PSF of the same model for DBS, which needs a small kernel: the 2-D inverse
// Fourier transform of exp(-|f|/β) is p(r) ∝ (a² + r²)^(-3/2) with a = 1/(2πβ),
// β = (c·ln L + d)·180/(π·S) cycles/pixel (a = 1.61 px at S = 3000), scaled as H(0) = 1
// asks: p(r) = a/(2π)·(a² + r²)^(-3/2). Sampled at integer offsets on a (2r+1)² square,
// r = round(5a) (8 at S = 3000, so 17×17). The truncation keeps 83 % of the PSF's mass
// (its tails fall as 1/r³) and the weights are not renormalised. The error figures do not
// use it (EyeFilter above is the metric).
struct Psf {
  int radius = 0;
  std::vector<float> weights;  // (2r+1)², row-major, weights[(dy + r)(2r+1) + dx + r]
  double sum() const {
    double s = 0;
    for (float w : weights) s += w;
    return s;
  }
  float at(int dx, int dy) const { return weights[(dy + radius) * (2 * radius + 1) + dx + radius]; }
};
Psf nasanen_psf(const ViewingCondition& viewing);

}  // namespace phosphor::metrics
