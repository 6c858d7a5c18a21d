#include "sim/display_model.h"

#include "driver/encode.h"
#include "driver/storage.h"

namespace phosphor::sim {

DisplayModel::DisplayModel(DisplaySpec spec) : spec_(std::move(spec)) {
  validate(spec_);
  // Power-on memory: level 0 everywhere (a framebuffer of zero bytes is not a level for
  // every storage mode, e.g. a grid-voltage code at cut-off).
  framebuffer_ = encode(spec_, LevelFrame(spec_.width, spec_.height, 1));
}

void DisplayModel::load_framebuffer(const std::vector<uint8_t>& bytes) {
  decode_plane(spec_, bytes, Plane::kPrevious);  // rejects bytes that encode no level
  decode(spec_, bytes);                          // before anything changes
  framebuffer_ = bytes;
}

Frame<float> DisplayModel::relative_luminance(Plane plane) const {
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
