// The simulated display: what light each stored framebuffer value emits.
#pragma once

#include <cstdint>
#include <vector>

#include "driver/display_spec.h"
#include "driver/frame.h"
#include "driver/layout.h"
#include "driver/level_frame.h"

namespace phosphor::sim {

// The light a frame of levels makes on the display, relative to each channel's peak, as
// DisplayModel emits it: each level's stored code through the storage mode's transfer
// (shown_level_light), so a grid-voltage display shows its DAC-rounded intensities rather
// than the ideal I_k; r, g, b from each colour component's own table. The error figures of
// `quantize`, `demo`, `render` and `report` all score this light.
Frame<float> shown_light(const DisplaySpec& spec, const LevelFrame& levels);

class DisplayModel {
 public:
  explicit DisplayModel(DisplaySpec spec);

  const DisplaySpec& spec() const { return spec_; }

  // Loads raw framebuffer bytes as a device would receive them (layout and storage
  // mode of the spec); throws Error(kInvalidInput) for bytes no level encodes.
  void load_framebuffer(const std::vector<uint8_t>& bytes);
  const std::vector<uint8_t>& framebuffer() const { return framebuffer_; }

  // Emitted (or, for reflective panels, reflected) light per pixel relative to the peak,
  // linear, 0..1, through the storage mode's own transfer: a grid-voltage code emits
  // a·(V − V_0)^γ at its DAC-rounded voltage, a fixed-point code its rounded fraction.
  // A colour display: Y = 0.2126 R + 0.7152 G + 0.0722 B of its components' light.
  Frame<float> relative_luminance(Plane plane = Plane::kCurrent) const;
  // The light itself: one channel (= relative_luminance) for a monochrome display, and
  // r, g, b (each relative to its own peak, linear) for a colour display.
  Frame<float> relative_light(Plane plane = Plane::kCurrent) const;

 private:
  DisplaySpec spec_;
  std::vector<uint8_t> framebuffer_;
};

}  // namespace phosphor::sim
