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
// PSNR (peak 1.0) after blurring both images with a Gaussian of sigma pixels (2·ceil(3σ)+1
// taps, normalised, circular boundary as the reference's baselines).
Figure gaussian_psnr(const Frame<float>& original, const Frame<float>& displayed,
                     const LevelTable& table, double sigma = 1.0);

// HVS-PSNR = 10·log10(1 / mean((h * (x − y))²)): the error the eye sees, h the Näsänen
// filter at the viewing condition (EyeFilter: applied on the DFT grid, H(0) = 1, so a
// circular convolution over the whole frame), x the original saturated to the display's
// range, both in linear light.
Figure hvs_psnr(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& table,
                const ViewingCondition& viewing = {});
// SSIM (Wang et al. 2004: 11×11 Gaussian window σ = 1.5, C1 = (0.01)², C2 = (0.03)², peak 1)
// between the two images after both are filtered by the eye (EyeFilter): on raw
// halftones SSIM measures dot noise, not the picture.
Figure ssim_hvs(const Frame<float>& original, const Frame<float>& displayed, const LevelTable& table,
                const ViewingCondition& viewing = {});
// Every figure above, in report order: hvs_psnr_db, gaussian_psnr_db, tone_bias, ssim_hvs.
std::vector<Figure> all_figures(const Frame<float>& original, const Frame<float>& displayed,
                                const LevelTable& table, const ViewingCondition& viewing = {});

// The figures above for any number of displayed frames against one original (every method
// of a report on the same frame). What depends only on the original — saturated to the
// display's range, blurred, seen through the eye and SSIM's window means — is computed
// once here; figures() filters each displayed frame once for all four. The functions
// above are this with one frame. Filtering is in double precision, so the HVS error
// h*x − h*y is exact to rounding.
class FigureReference {
 public:
  // Throws Error(kInvalidInput) for a frame that is not single-channel or a bad viewing
  // condition.
  FigureReference(const Frame<float>& original, const LevelTable& table, const ViewingCondition& viewing = {},
                  double gaussian_sigma = 1.0);

  // hvs_psnr_db, gaussian_psnr_db, tone_bias, ssim_hvs; `displayed` must be the size of the
  // original (Error(kInvalidInput) otherwise).
  std::vector<Figure> figures(const Frame<float>& displayed) const;
  Figure tone_bias(const Frame<float>& displayed) const;
  Figure gaussian_psnr(const Frame<float>& displayed) const;
  Figure hvs_psnr(const Frame<float>& displayed) const;
  Figure ssim_hvs(const Frame<float>& displayed) const;

 private:
  void check(const Frame<float>& displayed, const char* what) const;
  Figure hvs_psnr_seen(const Frame<double>& seen_displayed) const;
  Figure ssim_seen(const Frame<double>& seen_displayed) const;

  int width_ = 0, height_ = 0;
  ViewingCondition viewing_;
  double sigma_ = 1.0;
  EyeFilter eye_;
  Frame<float> saturated_;      // the original clamped to [I_0, I_{L-1}]
  Frame<double> blurred_;       // saturated_ through the Gaussian (circular)
  Frame<double> seen_;          // saturated_ through the eye (circular)
  Frame<double> seen_mean_;     // SSIM window mean of seen_
  Frame<double> seen_sq_mean_;  // SSIM window mean of seen_²
};

}  // namespace phosphor::metrics
