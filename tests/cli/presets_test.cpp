// `phosphor demo --display P` for every preset: the files agree with each other and with
// the display they claim, and the screen shows the levels in the preset's own colours.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "driver/encode.h"
#include "driver/presets.h"
#include "io/image_io.h"
#include "sim/screen.h"
#include "tests/cli/cli_runner.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

class DemoOnPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(DemoOnPreset, WritesACorrectScreenAndLevels) {
  const DisplaySpec& d = find_display_preset(GetParam());
  const fs::path dir = fs::temp_directory_path() / ("phosphor_preset_" + std::to_string(::getpid()) + "_" + d.name);
  fs::remove_all(dir);
  testing::CommandResult r = testing::run_phosphor("demo --display " + d.name + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // levels.pgm: one level per pixel, maxval L − 1, equal to the device's bytes decoded.
  const RawImage levels = read_pnm((dir / "levels.pgm").string());
  EXPECT_EQ(levels.maxval, d.level_count() - 1);
  ASSERT_EQ(levels.samples.width(), d.width);
  ASSERT_EQ(levels.samples.height(), d.height);
  std::ifstream fb_in(dir / "framebuffer.bin", std::ios::binary);
  const std::vector<uint8_t> fb((std::istreambuf_iterator<char>(fb_in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(fb.size(), framebuffer_size(d));
  const LevelFrame decoded = decode(d, fb);
  std::vector<size_t> histogram(d.level_count(), 0);
  for (size_t i = 0; i < decoded.samples().size(); ++i) {
    ASSERT_EQ(decoded.samples()[i], levels.samples.samples()[i]) << d.name << " pixel " << i;
    ++histogram[decoded.samples()[i]];
  }
  int used = 0;
  for (size_t c : histogram) used += c > 0;
  EXPECT_GE(used, std::min(d.level_count(), 2)) << "the demo uses more than one level";

  // The picture keeps the scene's tone: the mean displayed intensity of the levels is
  // the mean of the shaded intensity saturated to the display's range (ordered dither
  // preserves the mean), viewing condition: whole-frame average in linear light.
  const Frame<float> intensity = read_pfm((dir / "intensity.pfm").string());
  const std::vector<uint32_t> codes = stored_values(d);
  double shaded = 0, shown = 0;
  for (size_t i = 0; i < decoded.samples().size(); ++i) {
    shaded += std::clamp(static_cast<double>(intensity.samples()[i]), d.levels.min_intensity(), 1.0);
    shown += intensity_of_stored(d, codes[decoded.samples()[i]]);
  }
  shaded /= decoded.samples().size();
  shown /= decoded.samples().size();
  EXPECT_NEAR(shown, shaded, 0.02) << d.name;

  // screen.png: every pixel is its level's colour in the preset's theme.
  const RawImage screen = read_png((dir / "screen.png").string());
  ASSERT_EQ(screen.samples.width(), d.width);
  ASSERT_EQ(screen.samples.height(), d.height);
  ASSERT_EQ(screen.samples.channels(), 3);
  std::vector<std::array<int, 3>> colour(d.level_count());
  for (int k = 0; k < d.level_count(); ++k) {
    const Frame<float> one(1, 1, 1, static_cast<float>(intensity_of_stored(d, codes[k])));
    const Frame<uint8_t> px = sim::render_screen(one, {1, 0, d.theme});
    colour[k] = {px.at(0, 0, 0), px.at(0, 0, 1), px.at(0, 0, 2)};
  }
  for (int y = 0; y < d.height; y += 3) {
    for (int x = 0; x < d.width; x += 3) {
      const auto& want = colour[decoded.at(x, y)];
      for (int c = 0; c < 3; ++c) ASSERT_EQ(screen.samples.at(x, y, c), want[c]) << d.name << " " << x << "," << y;
    }
  }
  const auto report = nlohmann::json::parse(std::ifstream(dir / "report.json"));
  EXPECT_EQ(report["display"]["name"], d.name);
  EXPECT_EQ(report["display"]["levels"], d.level_count());
  EXPECT_EQ(report["display"]["level_intensity"].size(), static_cast<size_t>(d.level_count()));
  fs::remove_all(dir);
}

std::vector<std::string> preset_names(bool colour) {
  std::vector<std::string> names;
  for (const auto& d : display_presets()) {
    if (d.is_colour() == colour) names.push_back(d.name);
  }
  return names;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string n = p.param;
  for (char& c : n) if (c == '-') c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllPresets, DemoOnPreset, ::testing::ValuesIn(preset_names(false)), test_name);

// A colour preset: the scene stays in colour through every file.
class DemoOnColourPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(DemoOnColourPreset, KeepsColourInEveryFile) {
  const DisplaySpec& d = find_display_preset(GetParam());
  const fs::path dir = fs::temp_directory_path() / ("phosphor_colour_" + std::to_string(::getpid()) + "_" + d.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A red sphere on a blue floor: a scene whose colour must survive.
  std::ofstream(dir / "scene.json") << R"({"camera": {"eye": [0, 1.6, 4.2], "target": [0, 0.8, 0]},
    "ambient": 0.2,
    "materials": [{"name": "floor", "kd": [0.1, 0.2, 0.7]}, {"name": "ball", "kd": [0.9, 0.25, 0.1]}],
    "lights": [{"type": "point", "position": [2.5, 4, 3], "intensity": 3.5}],
    "spheres": [{"center": [0, 1, 0], "radius": 1, "material": "ball"}],
    "planes": [{"center": [0, 0, 0], "normal": [0, 1, 0], "half_size": 6, "material": "floor"}]})";
  const testing::CommandResult rendered = testing::run_phosphor(
      "render " + (dir / "scene.json").string() + " --display " + d.name + " --method fs --out " + dir.string());
  ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
  // The built-in scene runs too (demo), in colour.
  const testing::CommandResult demo = testing::run_phosphor("demo --display " + d.name + " --out " + (dir / "demo").string());
  ASSERT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_TRUE(fs::exists(dir / "demo" / "levels.ppm"));

  // intensity.pfm: the shaded frame in colour (PF), linear light.
  const Frame<float> intensity = read_pfm((dir / "intensity.pfm").string());
  ASSERT_EQ(intensity.channels(), 3);
  double spread = 0;  // the scene is not grey: r, g, b differ somewhere
  for (size_t p = 0; p < intensity.pixel_count(); ++p) {
    spread = std::max(spread, std::abs(double(intensity.samples()[3 * p]) - intensity.samples()[3 * p + 2]));
  }
  EXPECT_GT(spread, 0.05) << "the scene has coloured materials";

  // levels.ppm: k of r, g, b per pixel, equal to the device's bytes decoded.
  EXPECT_FALSE(fs::exists(dir / "levels.pgm"));
  const RawImage levels = read_pnm((dir / "levels.ppm").string());
  ASSERT_EQ(levels.samples.channels(), 3);
  EXPECT_EQ(levels.maxval, d.level_count() - 1);
  std::ifstream fb_in(dir / "framebuffer.bin", std::ios::binary);
  const std::vector<uint8_t> fb((std::istreambuf_iterator<char>(fb_in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(fb.size(), framebuffer_size(d));
  const LevelFrame decoded = decode(d, fb);
  ASSERT_EQ(decoded.samples().size(), levels.samples.samples().size());
  for (size_t i = 0; i < decoded.samples().size(); ++i) {
    ASSERT_EQ(decoded.samples()[i], levels.samples.samples()[i]) << d.name << " sample " << i;
  }

  // Each component keeps the scene's tone (error diffusion preserves the mean), whole
  // frame average in linear light, per component against its own range.
  for (int c = 0; c < 3; ++c) {
    const LevelTable& t = d.components[c].levels;
    double shaded = 0, shown = 0;
    for (size_t p = 0; p < decoded.pixel_count(); ++p) {
      shaded += std::clamp(static_cast<double>(intensity.samples()[3 * p + c]), t.min_intensity(), 1.0);
      shown += t[decoded.samples()[3 * p + c]];
    }
    EXPECT_NEAR(shown / decoded.pixel_count(), shaded / decoded.pixel_count(), 0.01) << d.name << " channel " << c;
  }

  // screen.png: each pixel is its components' light, sRGB-encoded.
  const RawImage screen = read_png((dir / "screen.png").string());
  ASSERT_EQ(screen.samples.channels(), 3);
  for (int y = 0; y < d.height; y += 7) {
    for (int x = 0; x < d.width; x += 7) {
      Frame<float> one(1, 1, 3);
      for (int c = 0; c < 3; ++c) one.at(0, 0, c) = static_cast<float>(d.components[c].levels[decoded.at(x, y, c)]);
      const Frame<uint8_t> px = sim::render_screen(one, {1, 0, "colour"});
      for (int c = 0; c < 3; ++c) ASSERT_EQ(screen.samples.at(x, y, c), px.at(0, 0, c)) << d.name << " " << x << "," << y;
    }
  }
  const auto report = nlohmann::json::parse(std::ifstream(dir / "report.json"));
  EXPECT_EQ(report["display"]["spec"]["components"].size(), 3u);
  EXPECT_EQ(report["errors"].size(), 12u);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(ColourPresets, DemoOnColourPreset, ::testing::ValuesIn(preset_names(true)), test_name);

TEST(DemoOnSpecFile, ADisplayFromJson) {
  const fs::path dir = fs::temp_directory_path() / ("phosphor_specfile_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.json") << R"({"name": "tiny-amber", "base": "crt32-640x480", "width": 80, "height": 60, "theme": "amber"})";
  testing::CommandResult r = testing::run_phosphor("demo --display " + (dir / "tiny.json").string() + " --out " + (dir / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_pnm((dir / "o" / "levels.pgm").string()).samples.width(), 80);
  std::ofstream(dir / "bad.json") << R"({"base": "crt32-640x480", "grid": {"gamma": "2.5"}})";
  r = testing::run_phosphor("demo --display " + (dir / "bad.json").string() + " --out " + (dir / "o").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.json: $.grid.gamma: expected a number"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(Play, FramesCarryPersistenceAndGhostingUnderPhysics) {
  const fs::path dir = fs::temp_directory_path() / ("phosphor_play_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A bright square moving right on black, 3 frames.
  std::string args;
  for (int i = 0; i < 3; ++i) {
    Frame<uint8_t> img(64, 48, 1, 0);
    for (int y = 20; y < 28; ++y)
      for (int x = 8 + 16 * i; x < 16 + 16 * i; ++x) img.at(x, y) = 255;
    const std::string p = (dir / ("f" + std::to_string(i) + ".pgm")).string();
    write_pgm(p, img, 255);
    args += " " + p;
  }
  testing::CommandResult r = testing::run_phosphor("play" + args + " --display crt32-640x480 --physics --out " + (dir / "crt").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"screen-0001.png", "screen-0002.png", "screen-0003.png", "levels-0003.pgm"}) {
    EXPECT_TRUE(fs::exists(dir / "crt" / f)) << f;
  }
  // Frame 3: the square has moved on, but where it was in frame 1 the phosphor still
  // glows above the untouched background.
  const RawImage last = read_png((dir / "crt" / "screen-0003.png").string());
  const int sx = 640 / 64, sy = 480 / 48;  // the images are fitted to the display
  const int was_x = 12 * sx, y = 24 * sy, never_x = 60 * sx;
  EXPECT_GT(last.samples.at(was_x, y, 1), last.samples.at(never_x, y, 1)) << "afterglow of frame 1";
  r = testing::run_phosphor("play" + args + " --display crt32-640x480 --out " + (dir / "plain").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RawImage plain = read_png((dir / "plain" / "screen-0003.png").string());
  EXPECT_EQ(plain.samples.at(was_x, y, 1), plain.samples.at(never_x, y, 1)) << "no physics: no afterglow";

  r = testing::run_phosphor("play" + args + " --display epd4-800x480 --physics --out " + (dir / "epd").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RawImage epd = read_png((dir / "epd" / "screen-0003.png").string());
  // Where the square was in frame 2, frame 3's black keeps a ghost (g = 0.02) of its white.
  const int ex = 28 * 800 / 64, ey = 24 * 480 / 48, enever = 60 * 800 / 64;
  EXPECT_GT(epd.samples.at(ex, ey, 0), epd.samples.at(enever, ey, 0) + 5) << "ghost of the white square on black";
  fs::remove_all(dir);
}

TEST(DemoPhysics, ScreenThroughTheSpotModelAndTheStageIsReported) {
  const fs::path dir = fs::temp_directory_path() / ("phosphor_physics_" + std::to_string(::getpid()));
  testing::CommandResult r = testing::run_phosphor("demo --display crt32-640x480 --physics --scale 2 --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Gaussian spot"), std::string::npos) << r.output;
  EXPECT_EQ(read_png((dir / "screen.png").string()).samples.width(), 1280);
  const auto report = nlohmann::json::parse(std::ifstream(dir / "report.json"));
  bool ran = false;
  for (const auto& s : report["stages"]) ran |= s["name"] == "physics" && s["status"] == "run";
  EXPECT_TRUE(ran);
  r = testing::run_phosphor("demo --theme purple --out " + dir.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("unknown screen theme 'purple'"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace phosphor
