#include "sim/display_model.h"

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/storage.h"

namespace phosphor::sim {

DisplayModel::DisplayModel(DisplaySpec spec) : spec_(std::move(spec)) {
  validate(spec_);
  // Power-on memory: level 0 everywhere (a framebuffer of zero bytes is not a level for
  // every storage mode, e.g. a grid-voltage code at cut-off).
  framebuffer_ = encode(spec_, LevelFrame(spec_.width, spec_.height, spec_.channels()));
}

void DisplayModel::load_framebuffer(const std::vector<uint8_t>& bytes) {
  decode_plane(spec_, bytes, Plane::kPrevious);  // rejects bytes that encode no level
  decode(spec_, bytes);                          // before anything changes
  framebuffer_ = bytes;
}

Frame<float> shown_light(const DisplaySpec& spec, const LevelFrame& levels) {
  if (levels.channels() != spec.channels()) {
    throw Error(ErrorCode::kInternal, "a level frame of " + std::to_string(levels.channels()) +
                                          " channels for " + spec.name + ", which has " +
                                          std::to_string(spec.channels()));
  }
  std::vector<std::vector<float>> light;  // of each level, looked up once
  for (int c = 0; c < spec.channels(); ++c) light.push_back(shown_level_light(spec, c));
  Frame<float> out(levels.width(), levels.height(), levels.channels());
  for (size_t i = 0; i < levels.samples().size(); ++i) {
    out.samples()[i] = light[i % light.size()][levels.samples()[i]];
  }
  return out;
}

Frame<float> DisplayModel::relative_light(Plane plane) const {
  if (!spec_.is_colour()) return relative_luminance(plane);
  return shown_light(spec_, decode(spec_, framebuffer_));
}

Frame<float> DisplayModel::relative_luminance(Plane plane) const {
  if (spec_.is_colour()) {
    const Frame<float> rgb = relative_light(plane);
    Frame<float> out(spec_.width, spec_.height, 1);
    for (size_t p = 0; p < out.samples().size(); ++p) {
      double y = 0.0;
      for (int c = 0; c < 3; ++c) y += kRec709Luminance[c] * rgb.samples()[p * 3 + c];
      out.samples()[p] = static_cast<float>(y);
    }
    return out;
  }
  return shown_light(spec_, decode_plane(spec_, framebuffer_, plane));
}

}  // namespace phosphor::sim
