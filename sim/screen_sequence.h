// A run of frames on the emulated screen: each framebuffer shown in turn, the display's
// physical model (phosphor persistence, e-paper ghosting, beam spot) carried from frame to
// frame, every picture written as a numbered PNG (screen-0001.png, screen-0002.png, ...).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "sim/display_model.h"
#include "sim/epaper.h"
#include "sim/persistence.h"
#include "sim/screen.h"

namespace phosphor::sim {

class ScreenSequence {
 public:
  // physics: use spec.physics (spot σ, persistence τ at Δt = 1/refresh_hz, ghosting);
  // otherwise each frame is drawn on its own with `options` as given.
  ScreenSequence(DisplaySpec spec, ScreenOptions options, bool physics);

  // Shows one framebuffer (the device's bytes) and returns the picture.
  Frame<uint8_t> show(const std::vector<uint8_t>& framebuffer);
  // Shows it and writes <dir>/<prefix>-NNNN.png (numbered from 1); returns the path.
  std::string show_and_write(const std::vector<uint8_t>& framebuffer, const std::string& dir,
                             const std::string& prefix = "screen");

  int frames_shown() const { return frames_; }
  // The light of the latest frame before the theme is applied (relative, linear).
  const Frame<float>& light() const { return light_; }

 private:
  DisplayModel model_;
  ScreenOptions options_;
  bool physics_;
  PhosphorPersistence persistence_;
  std::optional<EpaperPanel> epaper_;
  Frame<float> light_;
  int frames_ = 0;
};

std::string numbered_frame_path(const std::string& dir, const std::string& prefix, int index);

}  // namespace phosphor::sim
