// The emulated screen: a display's emitted light drawn as an sRGB picture for a person
// (screen.png).
#pragma once

#include <string>

#include "driver/frame.h"

namespace phosphor::sim {

struct ScreenOptions {
  int scale = 1;               // device pixel → scale×scale picture pixels (nearest neighbour)
  int gap = 0;                 // dark picture pixels between device pixels (needs scale > gap)
  std::string theme = "white";  // white, green, amber (phosphors), lcd, epaper, colour
  // > 0: draw each pixel as a Gaussian beam spot of this σ (pixel pitches) instead of a
  // square, neighbours adding in linear light (sim/spot_profile.h); `gap` is then unused.
  double spot_sigma = 0.0;
};

// Throws Error(kInvalidInput) for an unknown theme name, listing the known ones
// (driver/display_spec.h: screen_theme_names()).
void check_theme(const std::string& theme);

// Relative luminance (linear, 0..1; or r, g, b light of a colour display, 3 channels) →
// 8-bit sRGB RGB picture.
Frame<uint8_t> render_screen(const Frame<float>& relative_luminance, const ScreenOptions& options);

}  // namespace phosphor::sim
