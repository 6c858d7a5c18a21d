#include "io/display_spec_json.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/presets.h"

namespace phosphor {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_display_spec(text, "spec.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DisplaySpecJson, EveryPresetSurvivesARoundTrip) {
  for (const DisplaySpec& d : display_presets()) {
    const DisplaySpec back = parse_display_spec(display_spec_to_json(d).dump(), "x.json");
    EXPECT_EQ(back.name, d.name);
    EXPECT_EQ(back.width, d.width);
    EXPECT_EQ(back.levels.intensities().size(), d.levels.intensities().size());
    for (int k = 0; k < d.level_count(); ++k) EXPECT_NEAR(back.levels[k], d.levels[k], 1e-15) << d.name;
    EXPECT_EQ(back.storage, d.storage);
    EXPECT_EQ(back.grid, d.grid);
    EXPECT_EQ(back.intensity, d.intensity);
    EXPECT_EQ(back.layout, d.layout);
    EXPECT_EQ(back.physics, d.physics);
    EXPECT_EQ(back.theme, d.theme);
    EXPECT_EQ(back.components, d.components) << d.name;
    if (!d.is_colour()) EXPECT_EQ(stored_values(back), stored_values(d)) << d.name;
  }
}

TEST(DisplaySpecJson, AColourDisplayHasLevelsPerComponent) {
  const DisplaySpec d = parse_display_spec(R"({
    "name": "rgb332-panel", "width": 16, "height": 8,
    "components": [
      {"name": "r", "levels": {"count": 8, "spacing": "srgb"}, "bits": 3, "shift": 5},
      {"name": "g", "levels": {"count": 8, "spacing": "linear"}, "bits": 3, "shift": 2},
      {"name": "b", "levels": {"table": [0, 0.2, 0.5, 1]}, "bits": 2, "shift": 0}]})", "c.json");
  ASSERT_TRUE(d.is_colour());
  EXPECT_EQ(d.theme, "colour") << "a colour display's default theme";
  EXPECT_EQ(d.layout.bits_per_pixel, 8) << "narrowest layout holding the pixel's 8 bits";
  EXPECT_EQ(d.components[0].levels.spacing(), LevelSpacing::kSrgb);
  EXPECT_EQ(d.components[1].levels.spacing(), LevelSpacing::kLinear);
  EXPECT_EQ(d.components[2].levels[1], 0.2);
  EXPECT_EQ(d.level_count(), 8);
  // A based spec keeps the preset's components.
  const DisplaySpec b = parse_display_spec(R"({"base": "rgb565-320x240", "width": 64, "height": 48})", "b.json");
  EXPECT_EQ(b.components, find_display_preset("rgb565-320x240").components);
  EXPECT_EQ(framebuffer_size(b), 64u * 48 * 2);
}

TEST(DisplaySpecJson, AFullSpecAndABasedSpec) {
  const DisplaySpec d = parse_display_spec(R"({
    "name": "tiny-crt", "width": 64, "height": 32,
    "levels": {"count": 16, "spacing": "logarithmic", "min_intensity": 0.02},
    "storage": "grid-voltage", "grid": {"gamma": 2.2, "cutoff": 0.1, "dac_bits": 8},
    "layout": {"order": "row-major", "bits_per_pixel": 8, "bit_order": "lsb-first", "pitch_bytes": 80},
    "theme": "amber", "physics": {"spot_sigma": 0.6, "persistence_ms": 30}})", "tiny.json");
  EXPECT_EQ(d.name, "tiny-crt");
  EXPECT_EQ(d.level_count(), 16);
  EXPECT_EQ(d.levels.spacing(), LevelSpacing::kLogarithmic);
  EXPECT_DOUBLE_EQ(d.grid.gamma, 2.2);
  EXPECT_EQ(row_pitch(d), 80);
  EXPECT_DOUBLE_EQ(d.physics.spot_sigma, 0.6);

  const DisplaySpec b = parse_display_spec(R"({"base": "ssd1306-128x64", "name": "ssd1306-128x32", "height": 32})", "b.json");
  EXPECT_EQ(b.height, 32);
  EXPECT_EQ(b.layout.order, MemoryOrder::kVerticalPages);
  EXPECT_EQ(framebuffer_size(b), 512u);

  const DisplaySpec t = parse_display_spec(R"({"width": 4, "height": 4, "levels": {"table": [0.0, 0.1, 0.5, 1.0]}})", "/x/user-table.json");
  EXPECT_EQ(t.name, "user-table");
  EXPECT_EQ(t.levels.spacing(), LevelSpacing::kTable);
  EXPECT_EQ(t.layout.bits_per_pixel, 2) << "narrowest layout that holds the codes";
}

TEST(DisplaySpecJson, BadSpecsNameTheFileAndThePath) {
  struct Case {
    const char* text;
    const char* needle;
  };
  const Case cases[] = {
      {"{", "not valid JSON"},
      {R"({"width": 8, "height": 8, "levels": {"count": 2}, "colour": 1})", "$.colour: unknown key"},
      {R"({"width": "8", "height": 8, "levels": {"count": 2}})", "$.width: expected an integer"},
      {R"({"width": 8, "height": 8})", "$.levels: missing"},
      {R"({"width": 8, "height": 8, "levels": {"count": 300}})", "$.levels.count: 300 is outside 2..256"},
      {R"({"width": 8, "height": 8, "levels": {"count": 4, "spacing": "cubic"}})", "$.levels.spacing: 'cubic' is not one of"},
      {R"({"width": 8, "height": 8, "levels": {"count": 4, "spacing": "logarithmic", "min_intensity": 0}})", "$.levels: minimum intensity"},
      {R"({"width": 8, "height": 8, "levels": {"table": [0.5, 0.2]}})", "$.levels: level table entry 1"},
      {R"({"base": "crt32-640x480", "grid": {"gamma": 9}})", "grid.gamma 9"},
      {R"({"base": "crt32-640x480", "grid": {"dac_bits": 4}})", "raise grid.dac_bits to at least"},
      {R"({"base": "nope"})", "$.base: unknown display 'nope'"},
      {R"({"base": "bilevel-640x480", "layout": {"order": "spiral"}})", "$.layout.order: 'spiral'"},
      {R"({"base": "bilevel-640x480", "layout": {"pitch_bytes": 10}})", "pitch 10 bytes is shorter"},
      {R"({"base": "bilevel-640x480", "width": 100000})", "$.width: 100000 is outside"},
      {R"({"base": "bilevel-640x480", "physics": {"ghosting": 1.5}})", "physics.ghosting"},
      {R"({"base": "bilevel-640x480", "theme": "purple"})",
       "$.theme: unknown screen theme 'purple'; known themes: white, green, amber, lcd, epaper, colour; fix: "},
      {R"({"width": 8, "height": 8, "levels": {"table": [0, "half", 1]}})",
       "$.levels.table[1]: expected a number, got string; fix: "},
      {R"({"width": 8, "height": 8, "components": [{"name": "r", "levels": {"count": 2}, "bits": 1, "shift": 0}]})",
       "$.components: holds 1 components; fix: give three: r, g, b"},
      {R"({"width": 8, "height": 8, "components": [{"name": "r", "levels": {"count": 2}, "bits": 1}]})",
       "$.components[0].shift: missing"},
      {R"({"width": 8, "height": 8, "components": [{"name": "r", "levels": {"count": 2}, "bits": 9, "shift": 0}]})",
       "$.components[0].bits: 9 is outside 1..8"},
      {R"({"width": 8, "height": 8, "components": [{"name": "r", "levels": {"count": 2, "spacing": "srgb", "min_intensity": 0.1}, "bits": 1, "shift": 0}]})",
       "$.components[0].levels.min_intensity: sRGB-coded levels start at 0"},
      {R"({"width": 8, "height": 8, "levels": {"count": 2}, "components": []})",
       "$.levels: a colour display has levels per component"},
      {R"({"base": "rgb565-320x240", "levels": {"count": 4}})", "$.levels: base 'rgb565-320x240' is a colour display"},
      {R"({"base": "rgb565-320x240", "components": [
           {"name": "r", "levels": {"count": 64}, "bits": 5, "shift": 11},
           {"name": "g", "levels": {"count": 64}, "bits": 6, "shift": 5},
           {"name": "b", "levels": {"count": 32}, "bits": 5, "shift": 0}]})",
       "components[0]: 64 levels do not fit in 5 bits"},
  };
  for (const Case& c : cases) {
    const std::string m = error_of(c.text);
    EXPECT_NE(m.find("spec.json"), std::string::npos) << m;
    EXPECT_NE(m.find(c.needle), std::string::npos) << c.text << "\n  said: " << m;
  }
}

TEST(DisplaySpecJson, ResolvePicksAFileOrAPreset) {
  const auto dir = std::filesystem::temp_directory_path() / ("phosphor_spec_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "mine.json") << R"({"base": "bilevel-640x480", "name": "mine", "width": 320})";
  EXPECT_EQ(resolve_display((dir / "mine.json").string()).width, 320);
  EXPECT_EQ(resolve_display("crt32-640x480").level_count(), 32);
  try {
    resolve_display((dir / "missing.json").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(DisplaySpecJson, TheDocumentedExampleFilesLoad) {
  const char* root = std::getenv("PHOSPHOR_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  int loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(root) + "/docs/displays")) {
    if (e.path().extension() != ".json") continue;
    const DisplaySpec d = load_display_spec(e.path().string());
    EXPECT_FALSE(d.name.empty()) << e.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 3);
}

}  // namespace
}  // namespace phosphor
