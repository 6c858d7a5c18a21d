#include "sim/epaper.h"

#include "driver/error.h"

namespace phosphor::sim {

EpaperPanel::EpaperPanel(Frame<float> initial, double ghosting)
    : shown_(std::move(initial)), ghosting_(ghosting) {
  if (!(ghosting >= 0.0 && ghosting < 1.0)) {
    throw Error(ErrorCode::kInvalidInput, "e-paper ghosting must be in [0, 1)");
  }
}

const Frame<float>& EpaperPanel::refresh(const Frame<float>& target) {
  if (target.width() != shown_.width() || target.height() != shown_.height()) {
    throw Error(ErrorCode::kInvalidInput, "e-paper refresh of a " + std::to_string(target.width()) + "x" +
                                              std::to_string(target.height()) + " image on a " +
                                              std::to_string(shown_.width()) + "x" +
                                              std::to_string(shown_.height()) + " panel");
  }
  const float g = static_cast<float>(ghosting_);
  for (size_t i = 0; i < shown_.samples().size(); ++i) {
    float& r = shown_.samples()[i];
    r = (1.0f - g) * target.samples()[i] + g * r;
  }
  ++refreshes_;
  return shown_;
}

}  // namespace phosphor::sim
