// The phosphor command run as a user runs it: files written, their agreement, and
// clear failures on bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "driver/encode.h"
#include "driver/presets.h"
#include "io/image_io.h"
#include "tests/cli/cli_runner.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phosphor_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::all, ec);
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(Cli, DemoWritesTheContractFilesAndTheyAgree) {
  const testing::CommandResult r = testing::run_phosphor("demo --out " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* stage : {"shade", "quantize", "encode", "display", "write", "total"}) {
    EXPECT_NE(r.output.find(stage), std::string::npos) << "stage table lacks " << stage;
  }
  for (const char* f : {"intensity.pfm", "levels.pgm", "screen.png", "report.json", "framebuffer.bin"}) {
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  }
  const DisplaySpec& d = find_display_preset(kDefaultDisplay);

  // levels.pgm equals the encoded framebuffer decoded.
  const RawImage levels = read_pnm((dir_ / "levels.pgm").string());
  EXPECT_EQ(levels.maxval, 1);
  ASSERT_EQ(levels.samples.width(), d.width);
  ASSERT_EQ(levels.samples.height(), d.height);
  std::ifstream fb_in(dir_ / "framebuffer.bin", std::ios::binary);
  std::vector<uint8_t> fb((std::istreambuf_iterator<char>(fb_in)), std::istreambuf_iterator<char>());
  const LevelFrame decoded = decode(d, fb);
  for (size_t i = 0; i < decoded.samples().size(); ++i) {
    ASSERT_EQ(decoded.samples()[i], levels.samples.samples()[i]) << "pixel " << i;
  }

  // intensity.pfm is the linear frame the levels came from: lit pixels are bright ones.
  const Frame<float> intensity = read_pfm((dir_ / "intensity.pfm").string());
  ASSERT_EQ(intensity.width(), d.width);
  double lit_mean = 0, dark_mean = 0;
  size_t lit = 0, dark = 0;
  for (size_t i = 0; i < decoded.samples().size(); ++i) {
    if (decoded.samples()[i]) lit_mean += intensity.samples()[i], ++lit;
    else dark_mean += intensity.samples()[i], ++dark;
  }
  ASSERT_GT(lit, 0u);
  ASSERT_GT(dark, 0u);
  EXPECT_GT(lit_mean / lit, dark_mean / dark);

  // screen.png shows the same pixels: white where lit.
  const RawImage screen = read_png((dir_ / "screen.png").string());
  ASSERT_EQ(screen.samples.width(), d.width);
  for (int y = 0; y < d.height; y += 7) {
    for (int x = 0; x < d.width; x += 5) {
      ASSERT_EQ(screen.samples.at(x, y, 0), decoded.at(x, y) ? 255 : 0) << x << "," << y;
    }
  }

  const auto report = nlohmann::json::parse(std::ifstream(dir_ / "report.json"));
  EXPECT_EQ(report["display"]["name"], kDefaultDisplay);
  EXPECT_EQ(report["display"]["levels"], 2);
  EXPECT_EQ(report["display"]["level_intensity"], nlohmann::json::array({0.0, 1.0}));
  EXPECT_EQ(report["method"], "ordered2");
  bool saw_skipped = false;
  for (const auto& s : report["stages"]) saw_skipped |= s["status"] == "skipped";
  EXPECT_TRUE(saw_skipped) << "the image-loading stage is reported as skipped";
  for (const auto& e : report["errors"]) EXPECT_FALSE(e["viewing_condition"].get<std::string>().empty());
}

// The demo scene is grey: on a colour display its r, g, b are rendered (equal), so the
// shade stage does not list colour as skipped; on a grey display it does.
TEST_F(Cli, GreySceneOnAColourDisplayDoesNotSkipColour) {
  auto shade_note = [&](const std::string& display) {
    const fs::path out = dir_ / display;
    const testing::CommandResult r = testing::run_phosphor("demo --display " + display + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto report = nlohmann::json::parse(std::ifstream(out / "report.json"));
    for (const auto& s : report["stages"]) {
      if (s["name"] == "shade") return s["note"].get<std::string>();
    }
    ADD_FAILURE() << "no shade stage in " << display;
    return std::string();
  };
  // The names after "skipped:", up to the next "; ", each followed by a space.
  auto skipped_names = [](const std::string& note) {
    const size_t from = note.find("skipped:");
    if (from == std::string::npos) return std::string();
    const size_t to = note.find(';', from);
    return note.substr(from, to == std::string::npos ? std::string::npos : to - from) + " ";
  };
  const std::string colour = shade_note("rgb565-320x240");
  EXPECT_EQ(skipped_names(colour).find(" colour "), std::string::npos) << colour;
  EXPECT_NE(colour.find("colour output: the scene is grey, so r = g = b"), std::string::npos) << colour;
  const std::string grey = shade_note(kDefaultDisplay);
  EXPECT_NE(skipped_names(grey).find(" colour "), std::string::npos) << grey;
  EXPECT_EQ(grey.find("colour output"), std::string::npos) << grey;
}

// With no device at all, a missing input is still what push reports (it reads its inputs
// before looking for a device).
TEST_F(Cli, PushNamesAMissingInputBeforeLookingForADevice) {
  for (const char* to : {"usb", "hid", "sim:ssd1306-128x64"}) {
    const testing::CommandResult r = testing::run_phosphor(std::string("push /nonexistent-input.png --to ") + to);
    EXPECT_NE(r.exit_code, 0) << to;
    EXPECT_NE(r.output.find("/nonexistent-input.png"), std::string::npos) << to << ": " << r.output;
    EXPECT_EQ(r.output.find("push: "), std::string::npos) << to << ": " << r.output;
  }
}

TEST_F(Cli, QuantizeAnImageAndRenderASceneFile) {
  fs::create_directories(dir_);
  Frame<uint8_t> img(64, 48, 1);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = static_cast<uint8_t>(x * 4);
  write_png((dir_ / "ramp.png").string(), img);
  testing::CommandResult r = testing::run_phosphor("quantize " + (dir_ / "ramp.png").string() + " --out " + (dir_ / "q").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "q" / "levels.pgm"));
  EXPECT_FALSE(fs::exists(dir_ / "q" / "intensity.pfm"));

  std::ofstream(dir_ / "s.json") << R"({"lights": [{"position": [0, 5, 5]}], "spheres": [{}]})";
  r = testing::run_phosphor("render " + (dir_ / "s.json").string() + " --out " + (dir_ / "r").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "r" / "intensity.pfm"));
}

TEST_F(Cli, ListShowsPresetsAndMethods) {
  testing::CommandResult r = testing::run_phosphor("list displays");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("bilevel-640x480"), std::string::npos);
  r = testing::run_phosphor("list methods");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("ordered2"), std::string::npos);
}

TEST_F(Cli, BadInputGivesAClearMessageAndNonZeroExit) {
  struct Case {
    std::string args;
    std::string needle;
  };
  fs::create_directories(dir_);
  std::ofstream(dir_ / "broken.json") << "{\"spheres\": [{\"radius\": 0}]}";
  const std::vector<Case> cases = {
      {"demo --frobnicate", "frobnicate"},
      {"", "subcommand"},
      {"demo --display nope", "unknown display 'nope'"},
      {"demo --method nope", "unknown method 'nope'"},
      {"demo --out /proc/phosphor-cannot-write", "--out"},
      {"render /nonexistent/scene.json --out " + dir_.string(), "/nonexistent/scene.json"},
      {"render " + (dir_ / "broken.json").string() + " --out " + dir_.string(), "$.spheres[0].radius"},
      {"quantize /nonexistent/image.png --out " + dir_.string(), "/nonexistent/image.png"},
      {"demo --scale 0", "scale"},
  };
  for (const Case& c : cases) {
    const testing::CommandResult r = testing::run_phosphor(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << c.args << " said: " << r.output;
  }
}

TEST_F(Cli, ReadOnlyOutFolderFailsBeforeAnyWork) {
  if (::geteuid() == 0) {
    // root ignores permission bits; a path under a regular file cannot be created either way.
    fs::create_directories(dir_);
    std::ofstream(dir_ / "file") << "x";
    const testing::CommandResult r = testing::run_phosphor("demo --out " + (dir_ / "file" / "sub").string());
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
    return;
  }
  fs::create_directories(dir_ / "ro");
  fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const testing::CommandResult r = testing::run_phosphor("demo --out " + (dir_ / "ro").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("not writable"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace phosphor
