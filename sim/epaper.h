// Electrophoretic (e-paper) panel: a refresh drives every pixel from the image it shows
// towards the new one, and some of the old image stays, a ghost:
//   R ← (1 − g)·I_new + g·R
// so ghosts of several earlier images add up across refreshes, each fading by g.
#pragma once

#include "driver/frame.h"

namespace phosphor::sim {

class EpaperPanel {
 public:
  // The panel starts showing `initial` (e.g. the controller's previous plane).
  EpaperPanel(Frame<float> initial, double ghosting);

  // One refresh towards `target` (the levels' reflectances); returns what the panel shows.
  const Frame<float>& refresh(const Frame<float>& target);
  const Frame<float>& reflectance() const { return shown_; }
  int refreshes() const { return refreshes_; }

 private:
  Frame<float> shown_;
  double ghosting_;
  int refreshes_ = 0;
};

}  // namespace phosphor::sim
