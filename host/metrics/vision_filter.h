// The eye as a low-pass filter: Näsänen's exponential contrast-sensitivity model
// (H(f) = exp(-f / (c·ln L + d)), c = 0.525, d = 3.91, L = 11 cd/m² average luminance;
// Näsänen 1984, as used for DBS by Kim & Allebach 2002), turned into a point-spread
// function on the device pixel grid for a declared viewing condition.
#pragma once

#include <string>
#include <vector>

#include "driver/frame.h"

namespace phosphor::metrics {

// Where the eye is: S = R·D, device resolution R in dots per inch times viewing distance
// D in inches. 3000 is 300 dpi at 10 inches (print); a 100 ppi monitor at 20 in is 2000.
struct ViewingCondition {
  double scale = 3000.0;
  double luminance = 11.0;  // cd/m², the model's average luminance L
  std::string describe() const;
};

// The spatial PSF: the 2-D inverse Fourier transform of exp(-|f|/β) is
// p(r) ∝ (a² + r²)^(-3/2) with a = 1/(2πβ), β = (c·ln L + d)·180/(π·S) cycles/pixel
// (a = 1.61 px at S = 3000), scaled as H(0) = 1 asks: p(r) = a/(2π)·(a² + r²)^(-3/2).
// Sampled at integer offsets on a (2r+1)² square, r = round(5a) (8 at S = 3000, so
// 17×17). The truncation keeps 83 % of the PSF's mass (its tails fall as 1/r³) and the
// weights are deliberately not renormalised: this is the sampled model the reference
// baselines and the goals were measured with, so the figures compare. A flat
// offset d is therefore seen as 0.83·d.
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

// Circular (wrap-around) 2-D convolution of a single-channel frame with the PSF.
Frame<float> filter(const Frame<float>& frame, const Psf& psf);
// The same in double precision (summed in double, stored in double), for figures that
// subtract two filtered frames: the one implementation behind filter() and the metrics.
// The PSF must be symmetric in dx, dy (every nasanen_psf is; another is Error(kInvalidInput)):
// rows ±dy and then columns ±dx are added before weighting, (r+1)² multiplies a pixel.
Frame<double> filter_exact(const Frame<float>& frame, const Psf& psf);
Frame<double> filter_exact(const Frame<double>& frame, const Psf& psf);

}  // namespace phosphor::metrics
