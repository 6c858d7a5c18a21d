#include "sim/display_model.h"

#include "driver/encode.h"

namespace phosphor::sim {

DisplayModel::DisplayModel(DisplaySpec spec) : spec_(std::move(spec)) {
  validate(spec_);
  framebuffer_.assign(framebuffer_size(spec_), 0);
}

void DisplayModel::load_framebuffer(const std::vector<uint8_t>& bytes) {
  decode(spec_, bytes);  // rejects bytes that encode no level before anything changes
  framebuffer_ = bytes;
}

Frame<float> DisplayModel::relative_luminance() const {
  const LevelFrame levels = decode(spec_, framebuffer_);
  Frame<float> out(spec_.width, spec_.height, 1);
  for (size_t i = 0; i < levels.samples().size(); ++i) {
    out.samples()[i] = static_cast<float>(spec_.levels[levels.samples()[i]]);
  }
  return out;
}

}  // namespace phosphor::sim
