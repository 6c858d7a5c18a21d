// `phosphor report` run as a user runs it: on the demo scene and on an image, the three
// files agree with each other, a progress bar goes to stderr, bad input fails clearly.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "host/quantize/quantizer.h"
#include "io/image_io.h"
#include "tests/cli/cli_runner.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

class ReportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phosphor_report_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  testing::CommandResult phosphor(const std::string& args) {
    return testing::run_phosphor(args, (dir_ / "stderr.txt").string());
  }
  fs::path dir_;
};

size_t lines(const fs::path& p) {
  std::ifstream in(p);
  size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

void expect_consistent_report(const fs::path& out) {
  ASSERT_TRUE(fs::exists(out / "report.csv"));
  ASSERT_TRUE(fs::exists(out / "report.svg"));
  const auto j = nlohmann::json::parse(std::ifstream(out / "report.json"));
  const size_t rows = j["rows"].size();
  EXPECT_GE(rows, 1u);
  EXPECT_EQ(lines(out / "report.csv"), rows + 1);
  std::stringstream svg;
  svg << std::ifstream(out / "report.svg").rdbuf();
  for (const auto& row : j["rows"]) {
    EXPECT_NE(svg.str().find(">" + row["method"].get<std::string>()), std::string::npos)
        << "the SVG labels " << row["method"];
    for (const auto& e : row["errors"]) EXPECT_FALSE(e["viewing_condition"].get<std::string>().empty());
  }
}

TEST_F(ReportCli, DemoSceneWritesCsvJsonSvgAndShowsProgress) {
  const testing::CommandResult r = phosphor("report --repeats 2 --out " + (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  EXPECT_NE(r.error.find("100%"), std::string::npos) << "progress bar on stderr: " << r.error;
  expect_consistent_report(dir_ / "o");
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "o" / "report.json"));
  EXPECT_GT(j["rows"].size(), quantize::methods().size());  // DBS once per dbs_passes value
  std::set<std::string> figures;
  for (const auto& e : j["rows"][0]["errors"]) figures.insert(e["name"].get<std::string>());
  EXPECT_EQ(figures, (std::set<std::string>{"gaussian_psnr_db", "hvs_psnr_db", "ssim_hvs", "tone_bias"}));
  EXPECT_EQ(j["preparation"][0]["name"], "shade");
  EXPECT_FALSE(j["skipped"].empty()) << "report.json says what was left out";
}

TEST_F(ReportCli, ImageInputAndQuietRun) {
  Frame<uint8_t> img(64, 48, 1);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = static_cast<uint8_t>(x * 4);
  write_png((dir_ / "ramp.png").string(), img);
  const testing::CommandResult r = phosphor("report " + (dir_ / "ramp.png").string() +
                               " --repeats 1 --quiet --out " + (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  EXPECT_EQ(r.error, "");
  expect_consistent_report(dir_ / "o");
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "o" / "report.json"));
  EXPECT_EQ(j["preparation"][0]["name"], "load");
  EXPECT_EQ(j["skipped"][0]["what"], "shading");
}

TEST_F(ReportCli, BadInputIsAClearError) {
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"report /nonexistent.png", "/nonexistent.png"},
      {"report /nonexistent.json", "/nonexistent.json"},
      {"report --repeats 0", "repeats"},
      {"report --method nope --out " + dir_.string(), "unknown method 'nope'"},
      {"report --display nope", "unknown display 'nope'"},
      {"report --out /proc/phosphor-cannot-write", "--out"},
  };
  for (const Case& c : cases) {
    const testing::CommandResult r = phosphor(c.args + " --quiet");
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE((r.output + r.error).find(c.needle), std::string::npos) << c.args << " said: " << r.output << r.error;
  }
}

}  // namespace
}  // namespace phosphor
