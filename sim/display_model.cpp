#include "sim/display_model.h"

#include "driver/encode.h"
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

Frame<float> DisplayModel::relative_light(Plane plane) const {
  if (!spec_.is_colour()) return relative_luminance(plane);
  const LevelFrame levels = decode(spec_, framebuffer_);
  const int channels = spec_.channels();
  Frame<float> out(spec_.width, spec_.height, channels);
  for (size_t i = 0; i < levels.samples().size(); ++i) {
    const int c = static_cast<int>(i % channels);
    out.samples()[i] = static_cast<float>(spec_.components[c].levels[levels.samples()[i]]);
  }
  return out;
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
  const LevelFrame levels = decode_plane(spec_, framebuffer_, plane);
  // The light of each level's own code, looked up once per level.
  const std::vector<uint32_t> codes = stored_values(spec_);
  std::vector<float> light(codes.size());
  for (size_t k = 0; k < codes.size(); ++k) {
    light[k] = static_cast<float>(intensity_of_stored(spec_, codes[k]));
  }
  Frame<float> out(spec_.width, spec_.height, 1);
  for (size_t i = 0; i < levels.samples().size(); ++i) out.samples()[i] = light[levels.samples()[i]];
  return out;
}

}  // namespace phosphor::sim
