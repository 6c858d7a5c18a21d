// Phosphor persistence: each pixel's light decays as L(t) = L_0·exp(−t/τ) and every
// refresh excites it again, L ← L·e^(−Δt/τ) + excitation.
#pragma once

#include "driver/frame.h"

namespace phosphor::sim {

class PhosphorPersistence {
 public:
  // tau_ms: decay constant τ (0: none, every frame stands alone); frame_ms: Δt.
  PhosphorPersistence(double tau_ms, double frame_ms);

  // e^(−Δt/τ), the share of a pixel's light left one frame later.
  double decay_per_frame() const { return decay_; }

  // One refresh with this frame's excitation (the levels' intensities). Returns the light
  // emitted during the frame, (1 − e^(−Δt/τ))·L: the integral of the decaying glow over
  // one frame, in units where a still picture shows its own intensity. A pixel switched
  // off keeps glowing for a few frames (a trail); one switched on reaches full brightness
  // over the same frames.
  Frame<float> advance(const Frame<float>& excitation);

  // The instantaneous state L right after the latest refresh.
  const Frame<float>& state() const { return state_; }

 private:
  double decay_;
  Frame<float> state_;
};

}  // namespace phosphor::sim
