// The CRT beam spot: each pixel's light spread as a Gaussian I(r) = I_peak·exp(−r²/2σ²)
// (σ in pixel pitches), the spots of neighbouring pixels adding in linear light.
#pragma once

#include "driver/frame.h"

namespace phosphor::sim {

// Spreads per-pixel relative luminance into a picture of `scale` samples per pixel pitch
// on each axis (sample centres at (i + 0.5)/scale pitches). Light is conserved: each
// pixel's spot carries its luminance times one pitch², so a uniformly lit field has its
// own luminance on average; for σ below about 0.5 pitch it ripples around that mean
// (brighter at pixel centres, darker between: scan-line structure), and the emulated
// screen clips peaks above the theme's brightest colour.
Frame<float> spread_spots(const Frame<float>& luminance, int scale, double sigma);

// The spot's amplitude: the value at its centre of one lone pixel of luminance 1,
// sampled `scale` times per pitch (about 1/(2πσ²)).
double spot_peak(double sigma, int scale);

}  // namespace phosphor::sim
