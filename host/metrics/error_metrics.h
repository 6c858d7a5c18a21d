// Error figures between a linear-intensity original and what the display shows, each in
// linear light and each with its viewing condition stated.
#pragma once

#include <string>
#include <vector>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"
#include "host/metrics/vision_filter.h"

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

// HVS-PSNR = 10·log10(1 / mean((h * (x − y))²)): the error the eye sees, h the Näsänen
// PSF at the viewing condition, x the original saturated to the display's range, both in
// linear light, circular boundary.
Figure hvs_psnr(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& table,
                const ViewingCondition& viewing = {});
// SSIM (Wang et al. 2004: 11×11 Gaussian window σ = 1.5, C1 = (0.01)², C2 = (0.03)², peak 1)
// between the two images after both are filtered by the eye (Näsänen PSF): on raw
// halftones SSIM measures dot noise, not the picture.
Figure ssim_hvs(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& table,
                const ViewingCondition& viewing = {});
// Every figure above, in report order: hvs_psnr_db, gaussian_psnr_db, tone_bias, ssim_hvs.
std::vector<Figure> all_figures(const Frame<float>& original, const Frame<float>& displayed,
                                const LevelTable& table, const ViewingCondition& viewing = {});

}  // namespace phosphor::metrics
