// Display spec files: a DisplaySpec as JSON, every parameter by name (docs/display-model.md).
//
//   {"name": "my-crt", "base": "crt32-640x480", "width": 320, "height": 240,
//    "levels": {"count": 32, "spacing": "logarithmic", "min_intensity": 0.02},
//    "storage": "grid-voltage", "grid": {"gamma": 2.5, "cutoff": 0.05, "dac_bits": 8},
//    "layout": {"order": "row-major", "bits_per_pixel": 8, "bit_order": "msb-first"}}
//
// "base" starts from a preset; every other key overrides it. Unknown keys, wrong types and
// invalid combinations are errors naming the file and the JSON path ($.grid.gamma).
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "driver/display_spec.h"

namespace phosphor {

// Parses a spec from JSON text; `source` names it in errors (a file path).
DisplaySpec parse_display_spec(const std::string& text, const std::string& source);
// Reads a spec file (bounded to 1 MiB).
DisplaySpec load_display_spec(const std::string& path);
// Every parameter, in the same shape parse_display_spec reads.
nlohmann::json display_spec_to_json(const DisplaySpec& spec);

// The --display argument: a spec file when it ends in ".json" or names an existing file,
// otherwise a preset name.
DisplaySpec resolve_display(const std::string& preset_or_path);

}  // namespace phosphor
