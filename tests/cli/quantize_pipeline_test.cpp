// Every quantizer method through the whole pipeline on every display preset, and the
// `phosphor quantize` command's --size flag and report.json figures.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "driver/presets.h"
#include "io/image_io.h"
#include "tests/cli/cli_runner.h"
#include "tools/phosphor/pipeline.h"

namespace phosphor::cli {
namespace {

namespace fs = std::filesystem;

class QuantizePipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phosphor_qp_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    Frame<uint8_t> image(40, 24, 1);
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 40; ++x) image.at(x, y) = static_cast<uint8_t>((x * 255 / 39 + y * 3) % 256);
    }
    image_ = (dir_ / "ramp.png").string();
    write_png(image_, image);
    Frame<uint8_t> colour(40, 24, 3);
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 40; ++x) {
        colour.at(x, y, 0) = static_cast<uint8_t>(x * 255 / 39);
        colour.at(x, y, 1) = static_cast<uint8_t>(y * 255 / 23);
        colour.at(x, y, 2) = static_cast<uint8_t>(255 - (x + y) * 4);
      }
    }
    colour_image_ = (dir_ / "colour.png").string();
    write_png(colour_image_, colour);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
  std::string image_;
  std::string colour_image_;
};

TEST_F(QuantizePipeline, EveryMethodRunsOnEveryPreset) {
  for (const DisplaySpec& preset : display_presets()) {
    for (const auto& m : quantize::methods()) {
      PipelineOptions o;
      o.display = preset;
      o.display.width = 40;  // a multiple of 8 for paged layouts; 24 rows likewise
      o.display.height = 24;
      o.display.layout.pitch_bytes = 0;
      o.method = m.name;
      o.quantize.dbs_passes = 1;
      o.out_dir = (dir_ / "out").string();
      PipelineInput in;
      in.image_path = preset.is_colour() ? colour_image_ : image_;
      in.source_name = in.image_path;
      const PipelineResult r = run_pipeline(in, o);
      // Four figures, for each colour component on a colour display.
      ASSERT_EQ(r.figures.size(), preset.is_colour() ? 12u : 4u) << preset.name << " " << m.name;
      for (const auto& f : r.figures) EXPECT_FALSE(std::isnan(f.value)) << preset.name << " " << m.name << " " << f.name;
      const RawImage levels =
          read_pnm((dir_ / "out" / (preset.is_colour() ? "levels.ppm" : "levels.pgm")).string());
      ASSERT_EQ(levels.samples.width(), 40) << preset.name << " " << m.name;
      ASSERT_EQ(levels.samples.height(), 24) << preset.name << " " << m.name;
      ASSERT_EQ(levels.samples.channels(), preset.channels()) << preset.name << " " << m.name;
      for (size_t i = 0; i < levels.samples.samples().size(); ++i) {
        ASSERT_LT(levels.samples.samples()[i], preset.channel_levels(static_cast<int>(i) % preset.channels()).levels())
            << preset.name << " " << m.name;
      }
    }
  }
}


TEST_F(QuantizePipeline, SizeFlagQuantizesAtTheImagesOwnSizeAndReportsEveryFigure) {
  const std::string out = (dir_ / "q").string();
  const testing::CommandResult r = testing::run_phosphor("quantize " + image_ + " --display epd4-800x480 --method fs --size 40x24 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("decoded to linear light"), std::string::npos) << r.output;
  const RawImage levels = read_pnm(out + "/levels.pgm");
  EXPECT_EQ(levels.samples.width(), 40);
  EXPECT_EQ(levels.maxval, 3);
  std::ifstream f(out + "/report.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["display"]["width"], 40);
  std::vector<std::string> names;
  for (const auto& e : j["errors"]) {
    names.push_back(e["name"]);
    EXPECT_FALSE(e["viewing_condition"].get<std::string>().empty());
  }
  EXPECT_EQ(names, (std::vector<std::string>{"hvs_psnr_db", "gaussian_psnr_db", "tone_bias", "ssim_hvs"}));

  // Without --size the image is fitted to the preset, and the stage says so.
  const testing::CommandResult fitted = testing::run_phosphor("quantize " + image_ + " --method bayer8 --out " + out);
  ASSERT_EQ(fitted.exit_code, 0) << fitted.output;
  EXPECT_NE(fitted.output.find("fitted"), std::string::npos) << fitted.output;

  // A colour display: the colour image keeps its colour, each component gets its figures.
  const testing::CommandResult c = testing::run_phosphor("quantize " + colour_image_ + " --display rgb565-320x240 --method fs --size 40x24 --out " + out);
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const RawImage colour_levels = read_pnm(out + "/levels.ppm");
  EXPECT_EQ(colour_levels.samples.channels(), 3);
  EXPECT_EQ(colour_levels.maxval, 63);
  // The red ramp runs left to right: its level rises across the frame, green does not.
  EXPECT_LT(colour_levels.samples.at(0, 12, 0) + 20, colour_levels.samples.at(39, 12, 0));
  const nlohmann::json cj = nlohmann::json::parse(std::ifstream(out + "/report.json"));
  std::vector<std::string> colour_names;
  for (const auto& e : cj["errors"]) {
    colour_names.push_back(e["name"]);
    EXPECT_NE(e["viewing_condition"].get<std::string>().find("colour component"), std::string::npos);
  }
  EXPECT_EQ(colour_names.size(), 12u);
  EXPECT_EQ(colour_names[0], "hvs_psnr_db_r");
  EXPECT_EQ(colour_names[11], "ssim_hvs_b");

  for (const char* bad : {"0x10", "40", "40x24x3", "axb", "99999x10"}) {
    const testing::CommandResult e = testing::run_phosphor("quantize " + image_ + " --size " + bad + " --out " + out);
    EXPECT_NE(e.exit_code, 0) << bad;
    EXPECT_NE(e.output.find("--size"), std::string::npos) << e.output;
  }
}

// --dbs-rounds reaches the search: more rounds, a lower error; it is in the help, and a
// count outside [0, kMaxDbsRounds] or not a number is refused, naming the flag.
TEST_F(QuantizePipeline, DbsRoundsFlagSetsThePerturbationRoundsAndRejectsBadCounts) {
  auto hvs_psnr = [&](const std::string& rounds) {
    const std::string out = (dir_ / ("r" + rounds)).string();
    const testing::CommandResult r = testing::run_phosphor("quantize " + image_ +
                                                           " --method dbs --size 40x24 --dbs-rounds " + rounds +
                                                           " --out " + out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(out + "/report.json"));
    return j["errors"][0]["value"].get<double>();
  };
  EXPECT_GT(hvs_psnr("4"), hvs_psnr("0"));

  const testing::CommandResult help = testing::run_phosphor("quantize --help");
  ASSERT_EQ(help.exit_code, 0) << help.output;
  EXPECT_NE(help.output.find("--dbs-rounds"), std::string::npos) << help.output;

  for (const std::string& bad : {std::string("-1"), std::to_string(quantize::kMaxDbsRounds + 1), std::string("two")}) {
    const testing::CommandResult e = testing::run_phosphor("quantize " + image_ + " --method dbs --dbs-rounds " + bad +
                                                           " --out " + (dir_ / "bad").string());
    EXPECT_NE(e.exit_code, 0) << bad;
    EXPECT_NE(e.output.find("--dbs-rounds"), std::string::npos) << bad << ": " << e.output;
    EXPECT_FALSE(fs::exists(dir_ / "bad")) << bad;
  }

  // Any other method has no rounds: the flag is refused, not ignored, and nothing is written.
  const testing::CommandResult other = testing::run_phosphor("quantize " + image_ + " --method fs --dbs-rounds 3 --out " +
                                                             (dir_ / "other").string());
  EXPECT_NE(other.exit_code, 0) << other.output;
  EXPECT_NE(other.output.find("--dbs-rounds 3"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("'fs'"), std::string::npos) << other.output;
  EXPECT_FALSE(fs::exists(dir_ / "other"));
}

}  // namespace
}  // namespace phosphor::cli
