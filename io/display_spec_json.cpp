#include "io/display_spec_json.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "driver/error.h"
#include "driver/presets.h"
#include "io/json_reader.h"

namespace phosphor {

namespace {
using nlohmann::json;

constexpr size_t kMaxSpecBytes = 1 << 20;

LevelTable read_levels(const JsonReader& r, const json& j, const std::string& path, const LevelTable* base) {
  r.check_keys(j, path, {"count", "spacing", "min_intensity", "table"});
  return r.at(path, [&] {
    if (j.contains("table")) {
      const json& t = j["table"];
      if (!t.is_array()) r.bad(path + ".table", "expected an array of intensities in [0, 1]");
      if (t.size() > 256) r.bad(path + ".table", "holds " + std::to_string(t.size()) + " entries; at most 256");
      if (j.contains("count") || j.contains("min_intensity")) {
        r.bad(path, "give either \"table\" or \"count\" (+ \"spacing\", \"min_intensity\"), not both");
      }
      if (j.contains("spacing") && j["spacing"] != "table") r.bad(path + ".spacing", "a table's spacing is \"table\"");
      std::vector<double> v;
      for (size_t i = 0; i < t.size(); ++i) v.push_back(r.number(t[i], path + ".table[" + std::to_string(i) + "]"));
      return LevelTable::from_table(std::move(v));
    }
    const int count = j.contains("count") ? r.integer(j["count"], path + ".count", 2, 256)
                                          : (base ? base->levels() : 0);
    if (!count) r.bad(path + ".count", "missing: give the level count L (2..256) or a \"table\"");
    LevelSpacing spacing = base && base->spacing() != LevelSpacing::kTable ? base->spacing() : LevelSpacing::kLinear;
    if (j.contains("spacing")) {
      spacing = r.choice<LevelSpacing>(j["spacing"], path + ".spacing",
                                       {{"linear", LevelSpacing::kLinear},
                                        {"logarithmic", LevelSpacing::kLogarithmic},
                                        {"srgb", LevelSpacing::kSrgb}});
    }
    if (spacing == LevelSpacing::kSrgb) {
      if (j.contains("min_intensity")) {
        r.bad(path + ".min_intensity", "sRGB-coded levels start at 0", "remove min_intensity or use \"linear\"");
      }
      return LevelTable::srgb(count);
    }
    double min_intensity = base ? base->min_intensity() : (spacing == LevelSpacing::kLogarithmic ? 0.01 : 0.0);
    r.opt(j, "min_intensity", path, min_intensity);
    return spacing == LevelSpacing::kLogarithmic ? LevelTable::logarithmic(count, min_intensity)
                                                 : LevelTable::linear(count, min_intensity);
  });
}

// A colour display's components: [{"name": "r", "levels": {...}, "bits": 5, "shift": 11}, ...].
std::vector<ColourComponent> read_components(const JsonReader& r, const json& j) {
  const json& a = r.array(j, "components", "$", 3);
  std::vector<ColourComponent> components;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string p = "$.components[" + std::to_string(i) + "]";
    r.check_keys(a[i], p, {"name", "levels", "bits", "shift"});
    for (const char* key : {"name", "levels", "bits", "shift"}) {
      if (!a[i].contains(key)) {
        r.bad(p + "." + key, "missing", "give every component its name, levels, bits and shift");
      }
    }
    ColourComponent c;
    c.name = r.string(a[i]["name"], p + ".name");
    c.levels = read_levels(r, a[i]["levels"], p + ".levels", nullptr);
    c.bits = r.integer(a[i]["bits"], p + ".bits", 1, 8);
    c.shift = r.integer(a[i]["shift"], p + ".shift", 0, 31);
    components.push_back(std::move(c));
  }
  if (components.size() != 3) {
    r.bad("$.components", "holds " + std::to_string(components.size()) + " components",
          "give three: r, g, b");
  }
  return components;
}

}  // namespace

DisplaySpec parse_display_spec(const std::string& text, const std::string& source) {
  const JsonReader r(source);
  const json j = r.parse(text);

  r.check_keys(j, "$", {"name", "description", "base", "width", "height", "levels", "storage",
                        "intensity", "grid", "layout", "peak_luminance", "theme", "physics",
                        "components"});
  DisplaySpec d;
  const bool has_base = j.contains("base");
  if (has_base) {
    d = r.at("$.base", [&] { return find_display_preset(r.string(j["base"], "$.base")); });
  }
  if (j.contains("name")) d.name = r.string(j["name"], "$.name");
  else if (!has_base) d.name = std::filesystem::path(source).stem().string();
  if (j.contains("description")) d.description = r.string(j["description"], "$.description");
  if (j.contains("width")) d.width = r.integer(j["width"], "$.width", 1, 16384);
  if (j.contains("height")) d.height = r.integer(j["height"], "$.height", 1, 16384);
  if (!d.width || !d.height) r.bad(!d.width ? "$.width" : "$.height", "missing: give the size in pixels (or a \"base\" preset)");
  if (j.contains("components")) {
    if (j.contains("levels")) {
      r.bad("$.levels", "a colour display has levels per component",
            "move them into $.components[i].levels and remove $.levels");
    }
    d.components = read_components(r, j);
    d.levels = finest_component_levels(d.components);
    if (!j.contains("theme")) d.theme = "colour";
  } else if (j.contains("levels")) {
    if (d.is_colour()) {
      r.bad("$.levels", "base '" + d.name + "' is a colour display with levels per component",
            "give \"components\" instead");
    }
    d.levels = read_levels(r, j["levels"], "$.levels", has_base ? &d.levels : nullptr);
  } else if (!has_base) {
    r.bad("$.levels", "missing: e.g. {\"count\": 4, \"spacing\": \"linear\"}");
  }
  if (j.contains("storage")) {
    d.storage = r.choice<StorageMode>(j["storage"], "$.storage",
                                      {{"level", StorageMode::kLevelNumber},
                                       {"intensity", StorageMode::kIntensity},
                                       {"grid-voltage", StorageMode::kGridVoltage}});
  }
  if (j.contains("intensity")) {
    const json& s = j["intensity"];
    r.check_keys(s, "$.intensity", {"format", "bits"});
    if (s.contains("format")) {
      d.intensity.format = r.choice<IntensityFormat>(s["format"], "$.intensity.format",
                                                     {{"fixed-point", IntensityFormat::kFixedPoint},
                                                      {"float32", IntensityFormat::kFloat32}});
    }
    if (s.contains("bits")) d.intensity.bits = r.integer(s["bits"], "$.intensity.bits", 1, 32);
  }
  if (j.contains("grid")) {
    const json& g = j["grid"];
    r.check_keys(g, "$.grid", {"gamma", "cutoff", "dac_bits", "gain"});
    r.opt(g, "gamma", "$.grid", d.grid.gamma);
    r.opt(g, "cutoff", "$.grid", d.grid.cutoff);
    r.opt(g, "gain", "$.grid", d.grid.gain);
    if (g.contains("dac_bits")) d.grid.dac_bits = r.integer(g["dac_bits"], "$.grid.dac_bits", 1, 16);
  }
  if (j.contains("layout")) {
    const json& l = j["layout"];
    r.check_keys(l, "$.layout", {"order", "bits_per_pixel", "bit_order", "pitch_bytes"});
    if (l.contains("order")) {
      d.layout.order = r.choice<MemoryOrder>(l["order"], "$.layout.order",
                                             {{"row-major", MemoryOrder::kRowMajor},
                                              {"vertical-pages", MemoryOrder::kVerticalPages},
                                              {"line-addressed", MemoryOrder::kLineAddressed},
                                              {"two-plane", MemoryOrder::kTwoPlane}});
    }
    if (l.contains("bits_per_pixel")) d.layout.bits_per_pixel = r.integer(l["bits_per_pixel"], "$.layout.bits_per_pixel", 1, 32);
    if (l.contains("bit_order")) {
      d.layout.bit_order = r.choice<BitOrder>(l["bit_order"], "$.layout.bit_order",
                                              {{"msb-first", BitOrder::kMsbFirst}, {"lsb-first", BitOrder::kLsbFirst}});
    }
    if (l.contains("pitch_bytes")) d.layout.pitch_bytes = r.integer(l["pitch_bytes"], "$.layout.pitch_bytes", 0, 1 << 20);
  } else if (!has_base) {
    // The narrowest packed row-major layout that holds the stored codes.
    const int bits = stored_bits(d);
    d.layout.bits_per_pixel = bits <= 1 ? 1 : bits <= 2 ? 2 : bits <= 4 ? 4 : bits <= 8 ? 8 : bits <= 16 ? 16 : 32;
  }
  r.opt(j, "peak_luminance", "$", d.peak_luminance);
  if (j.contains("theme")) {
    d.theme = r.string(j["theme"], "$.theme");
    if (!is_screen_theme(d.theme)) {
      r.bad("$.theme", "unknown screen theme '" + d.theme + "'; known themes: " + screen_theme_list(),
            "use one of those names");
    }
  }
  if (j.contains("physics")) {
    const json& p = j["physics"];
    r.check_keys(p, "$.physics", {"spot_sigma", "persistence_ms", "refresh_hz", "ghosting"});
    r.opt(p, "spot_sigma", "$.physics", d.physics.spot_sigma);
    r.opt(p, "persistence_ms", "$.physics", d.physics.persistence_ms);
    r.opt(p, "refresh_hz", "$.physics", d.physics.refresh_hz);
    r.opt(p, "ghosting", "$.physics", d.physics.ghosting);
  }
  try {
    validate(d);
  } catch (const Error& e) {
    // validate() names the field as the JSON path under $ spells it (grid.dac_bits ...).
    throw Error(e.code(), source + ": " + e.what());
  }
  return d;
}

DisplaySpec load_display_spec(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(ErrorCode::kIo, path + ": cannot read the display spec (" + ec.message() + ")");
  if (size > kMaxSpecBytes) {
    throw Error(ErrorCode::kLimit, path + ": display spec of " + std::to_string(size) +
                                       " bytes is past the 1 MiB limit");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::kIo, path + ": cannot open the display spec");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_display_spec(text.str(), path);
}

namespace {
json levels_to_json(const LevelTable& t) {
  if (t.spacing() == LevelSpacing::kTable) return {{"table", t.intensities()}};
  if (t.spacing() == LevelSpacing::kSrgb) return {{"count", t.levels()}, {"spacing", "srgb"}};
  return {{"count", t.levels()}, {"spacing", to_string(t.spacing())}, {"min_intensity", t.min_intensity()}};
}
}  // namespace

json display_spec_to_json(const DisplaySpec& d) {
  json j;
  j["name"] = d.name;
  j["description"] = d.description;
  j["width"] = d.width;
  j["height"] = d.height;
  if (d.is_colour()) {
    for (const ColourComponent& c : d.components) {
      j["components"].push_back(
          {{"name", c.name}, {"levels", levels_to_json(c.levels)}, {"bits", c.bits}, {"shift", c.shift}});
    }
  } else {
    j["levels"] = levels_to_json(d.levels);
  }
  j["storage"] = to_string(d.storage);
  j["intensity"] = {{"format", to_string(d.intensity.format)}, {"bits", d.intensity.bits}};
  j["grid"] = {{"gamma", d.grid.gamma}, {"cutoff", d.grid.cutoff}, {"dac_bits", d.grid.dac_bits},
               {"gain", d.grid.gain}};
  j["layout"] = {{"order", to_string(d.layout.order)},
                 {"bits_per_pixel", d.layout.bits_per_pixel},
                 {"bit_order", to_string(d.layout.bit_order)},
                 {"pitch_bytes", d.layout.pitch_bytes}};
  j["peak_luminance"] = d.peak_luminance;
  j["theme"] = d.theme;
  j["physics"] = {{"spot_sigma", d.physics.spot_sigma},
                  {"persistence_ms", d.physics.persistence_ms},
                  {"refresh_hz", d.physics.refresh_hz},
                  {"ghosting", d.physics.ghosting}};
  return j;
}

DisplaySpec resolve_display(const std::string& value) {
  const bool json_name = value.size() > 5 && value.compare(value.size() - 5, 5, ".json") == 0;
  std::error_code ec;
  if (json_name || std::filesystem::is_regular_file(value, ec)) return load_display_spec(value);
  return find_display_preset(value);
}

}  // namespace phosphor
