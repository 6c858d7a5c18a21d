#include "sim/persistence.h"

#include <cmath>

#include "driver/error.h"

namespace phosphor::sim {

PhosphorPersistence::PhosphorPersistence(double tau_ms, double frame_ms) {
  if (!(tau_ms >= 0.0) || !(frame_ms > 0.0)) {
    throw Error(ErrorCode::kInvalidInput, "persistence needs τ >= 0 ms and a frame time > 0 ms");
  }
  decay_ = tau_ms > 0.0 ? std::exp(-frame_ms / tau_ms) : 0.0;
}

Frame<float> PhosphorPersistence::advance(const Frame<float>& excitation) {
  if (state_.width() != excitation.width() || state_.height() != excitation.height()) {
    state_ = Frame<float>(excitation.width(), excitation.height(), excitation.channels());
  }
  Frame<float> emitted(excitation.width(), excitation.height(), excitation.channels());
  const float d = static_cast<float>(decay_);
  for (size_t i = 0; i < state_.samples().size(); ++i) {
    float& l = state_.samples()[i];
    l = l * d + excitation.samples()[i];
    emitted.samples()[i] = (1.0f - d) * l;
  }
  return emitted;
}

}  // namespace phosphor::sim
