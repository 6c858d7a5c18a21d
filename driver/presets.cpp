#include "driver/presets.h"

#include "driver/error.h"

namespace phosphor {

namespace {
std::vector<DisplaySpec> make_presets() {
  std::vector<DisplaySpec> presets;

  DisplaySpec bilevel;
  bilevel.name = "bilevel-640x480";
  bilevel.description = "bilevel monitor, on/off pixels, white phosphor (the default)";
  bilevel.width = 640;
  bilevel.height = 480;
  bilevel.levels = LevelTable::linear(2);
  bilevel.storage = StorageMode::kLevelNumber;
  bilevel.layout = FramebufferLayout{1, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
  bilevel.theme = "white";
  presets.push_back(bilevel);

  for (const auto& p : presets) validate(p);
  return presets;
}
}  // namespace

const std::vector<DisplaySpec>& display_presets() {
  static const std::vector<DisplaySpec> presets = make_presets();
  return presets;
}

const DisplaySpec& find_display_preset(const std::string& name) {
  for (const auto& p : display_presets()) {
    if (p.name == name) return p;
  }
  std::string known;
  for (const auto& p : display_presets()) known += (known.empty() ? "" : ", ") + p.name;
  throw Error(ErrorCode::kNotFound, "unknown display '" + name + "'; known displays: " + known +
                                        " (see 'phosphor list displays')");
}

}  // namespace phosphor
