// Built-in display presets (`phosphor list displays`).
#pragma once

#include <string>
#include <vector>

#include "driver/display_spec.h"

namespace phosphor {

inline constexpr const char* kDefaultDisplay = "bilevel-640x480";

const std::vector<DisplaySpec>& display_presets();

// The preset with this name; throws Error(kNotFound) listing the known names.
const DisplaySpec& find_display_preset(const std::string& name);

}  // namespace phosphor
