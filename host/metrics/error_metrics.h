// Error figures between a linear-intensity original and what the display shows, each in
// linear light and each with its viewing condition stated.
#pragma once

#include <string>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"

namespace phosphor::metrics {

struct Figure {
  std::string name;               // "tone_bias", "gaussian_psnr_db", …
  double value = 0.0;
  std::string viewing_condition;  // how the eye is modelled when the figure is computed
};

// The displayed frame in linear light: I_k of each pixel's level.
Frame<float> displayed_intensity(const LevelFrame& levels, const LevelTable& table);

// Mean of (displayed - original), original saturated to the display's range.
Figure tone_bias(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& table);
// PSNR (peak 1.0) after blurring both images with a Gaussian of sigma pixels.
Figure gaussian_psnr(const Frame<float>& original, const Frame<float>& displayed,
                     const LevelTable& table, double sigma = 1.0);

}  // namespace phosphor::metrics
