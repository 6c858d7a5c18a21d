// The CRT beam spot: each pixel's light spread as a Gaussian I(r) = I_peak·exp(−r²/2σ²)
// (σ in pixel pitches), the spots of neighbouring pixels adding in linear light.
#pragma once

#include "driver/frame.h"

namespace phosphor::sim {

// Spreads per-pixel relative luminance into a picture of `scale` samples per pixel pitch
// on each axis (sample centres at (i + 0.5)/scale pitches). The spot's peak is
// normalised so that a uniformly lit field shows its own luminance at the pixel centres;
// between centres it dips (scan-line structure) for σ below about 0.5 pitch.
Frame<float> spread_spots(const Frame<float>& luminance, int scale, double sigma);

// Peak (centre) value of one lone lit pixel of luminance 1 under that normalisation.
double lone_spot_peak(double sigma);

}  // namespace phosphor::sim
