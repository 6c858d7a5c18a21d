// `phosphor report` run as a user runs it: on the demo scene and on an image, the three
// files agree with each other, a progress bar goes to stderr, bad input fails clearly.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <map>
#include <set>
#include <sstream>

#include "host/quantize/quantizer.h"
#include "io/image_io.h"
#include "tests/cli/cli_runner.h"
#include "tests/cli/svg_text_bounds.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

class ReportCli : public ::testing::Test {
 public:
  testing::CommandResult phosphor(const std::string& args) {
    return testing::run_phosphor(args, (dir_ / "stderr.txt").string());
  }

 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phosphor_report_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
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
  testing::expect_text_inside_panels(svg.str());
  for (const auto& row : j["rows"]) {
    EXPECT_NE(svg.str().find(">" + row["method"].get<std::string>()), std::string::npos)
        << "the SVG labels " << row["method"];
    for (const auto& e : row["errors"]) EXPECT_FALSE(e["viewing_condition"].get<std::string>().empty());
  }
}

TEST_F(ReportCli, DemoSceneWritesCsvJsonSvgAndShowsProgress) {
  // The embedded default scene on the smallest preset: the test is about the files, not the size.
  const testing::CommandResult r =
      phosphor("report --repeats 2 --display ssd1306-128x64 --out " + (dir_ / "o").string());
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
                               " --repeats 1 --quiet --display ssd1306-128x64 --out " + (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  EXPECT_EQ(r.error, "");
  expect_consistent_report(dir_ / "o");
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "o" / "report.json"));
  EXPECT_EQ(j["preparation"][0]["name"], "load");
  EXPECT_EQ(j["skipped"][0]["what"], "shading");
}

// report.csv as rows of column name → field (quoted fields unquoted).
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> lines;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.emplace_back();
      } else {
        fields.back() += c;
      }
    }
    lines.push_back(fields);
  }
  std::vector<std::map<std::string, std::string>> rows;
  for (size_t l = 1; l < lines.size(); ++l) {
    EXPECT_EQ(lines[l].size(), lines[0].size()) << "line " << l + 1 << " of " << p;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < lines[0].size() && i < lines[l].size(); ++i) row[lines[0][i]] = lines[l][i];
    rows.push_back(row);
  }
  return rows;
}

// A figure's value in a report.json: a number, or "inf" / "-inf" / "nan" (JSON has none).
double figure_value(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : std::stod(v.get<std::string>()); }

// A 96×64 sRGB picture with different content in r, g and b.
std::string write_colour_image(const fs::path& dir) {
  Frame<uint8_t> img(96, 64, 3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 96; ++x) {
      img.at(x, y, 0) = static_cast<uint8_t>(x * 255 / 95);
      img.at(x, y, 1) = static_cast<uint8_t>(y * 255 / 63);
      img.at(x, y, 2) = static_cast<uint8_t>((x * 7 + y * 13) % 256);
    }
  }
  const std::string path = (dir / "colour.png").string();
  write_png(path, img);
  return path;
}

// On a colour display `report` quantizes each channel against its own component's levels
// and reports every figure per component: for each method, the same twelve figures that
// `quantize` (an image) or `demo` (the demo scene) writes for that input, method and
// display, in report.csv (to its 8 significant digits) and in report.json (exactly), and
// a headline figure per kind that is the worst component's.
void expect_report_matches_pipeline(ReportCli& t, const fs::path& dir, const std::string& display,
                                    const std::string& image, const std::vector<std::string>& methods,
                                    const std::string& levels, const std::map<std::string, int>& component_levels) {
  std::string method_flags;
  for (const std::string& m : methods) method_flags += " --method " + m;
  const fs::path out = dir / ("report-" + display);
  const testing::CommandResult r = t.phosphor("report " + image + " --display " + display + method_flags +
                                              " --repeats 1 --quiet --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  expect_consistent_report(out);
  const auto csv = read_csv(out / "report.csv");
  const auto json = nlohmann::json::parse(std::ifstream(out / "report.json"));
  ASSERT_EQ(csv.size(), methods.size());
  ASSERT_EQ(json["rows"].size(), methods.size());
  for (const std::string& m : methods) {
    SCOPED_TRACE(display + " " + (image.empty() ? "demo scene" : image) + " " + m);
    // Rows come in registry order; find this method's.
    size_t i = 0;
    while (i < csv.size() && csv[i].at("method") != m) ++i;
    ASSERT_LT(i, csv.size()) << "no row for " << m;
    EXPECT_EQ(json["rows"][i]["method"], m);
    EXPECT_EQ(csv[i].at("levels"), levels);
    EXPECT_EQ(json["rows"][i]["levels"], levels);
    EXPECT_EQ(json["rows"][i]["component_levels"], nlohmann::json(component_levels));

    const fs::path qout = dir / ("pipeline-" + display + "-" + m);
    const testing::CommandResult q = t.phosphor((image.empty() ? "demo" : "quantize " + image) + " --display " +
                                                display + " --method " + m + " --out " + qout.string());
    ASSERT_EQ(q.exit_code, 0) << q.output << q.error;
    const auto pipeline = nlohmann::json::parse(std::ifstream(qout / "report.json"));
    ASSERT_EQ(pipeline["errors"].size(), 12u) << "four figures for each of r, g, b";
    std::map<std::string, double> reported;
    for (const auto& e : json["rows"][i]["errors"]) reported[e["name"].get<std::string>()] = figure_value(e["value"]);
    for (const auto& e : pipeline["errors"]) {
      const std::string name = e["name"].get<std::string>();
      const double want = figure_value(e["value"]);
      ASSERT_TRUE(reported.count(name)) << name;
      EXPECT_DOUBLE_EQ(reported[name], want) << name << " in report.json";
      const double in_csv = std::stod(csv[i].at(name));
      if (std::isfinite(want)) {
        EXPECT_NEAR(in_csv, want, 1e-7 * std::abs(want) + 1e-12) << name << " in report.csv";
      } else {
        EXPECT_EQ(in_csv, want) << name << " in report.csv";
      }
      EXPECT_EQ(csv[i].at(name + "_viewing_condition"), e["viewing_condition"].get<std::string>()) << name;
    }
    // The headline the SVG plots: the worst component.
    EXPECT_DOUBLE_EQ(reported.at("gaussian_psnr_db"),
                     std::min({reported.at("gaussian_psnr_db_r"), reported.at("gaussian_psnr_db_g"),
                               reported.at("gaussian_psnr_db_b")}));
    EXPECT_NE(csv[i].at("gaussian_psnr_db_viewing_condition").find("worst of the colour components r, g, b"),
              std::string::npos);
  }
  std::stringstream svg;
  svg << std::ifstream(out / "report.svg").rdbuf();
  EXPECT_NE(svg.str().find("r/g/b " + levels + " levels"), std::string::npos) << "the SVG names each component's levels";
}

const std::map<std::string, int> kRgb565Levels = {{"r", 32}, {"g", 64}, {"b", 32}};
const std::map<std::string, int> kXrgb8888Levels = {{"r", 256}, {"g", 256}, {"b", 256}};

// Four CLI runs per case, so a few seconds each; one case per display and input.
TEST_F(ReportCli, ColourImageOnRgb565MatchesQuantize) {
  expect_report_matches_pipeline(*this, dir_, "rgb565-320x240", write_colour_image(dir_),
                                 {"fs", "random", "bayer4"}, "32/64/32", kRgb565Levels);
}

TEST_F(ReportCli, DemoSceneOnRgb565MatchesDemo) {
  expect_report_matches_pipeline(*this, dir_, "rgb565-320x240", "", {"fs", "random"}, "32/64/32", kRgb565Levels);
}

TEST_F(ReportCli, ColourImageOnXrgb8888MatchesQuantize) {
  expect_report_matches_pipeline(*this, dir_, "xrgb8888-800x480", write_colour_image(dir_), {"sierra-lite"},
                                 "256/256/256", kXrgb8888Levels);
}

TEST_F(ReportCli, DemoSceneOnXrgb8888MatchesDemo) {
  expect_report_matches_pipeline(*this, dir_, "xrgb8888-800x480", "", {"bayer4"}, "256/256/256",
                                 kXrgb8888Levels);
}

// A monochrome display keeps one level count and the four figures, as before colour.
TEST_F(ReportCli, GreyDisplayKeepsOneLevelCountAndFourFigures) {
  const testing::CommandResult r = phosphor("report " + write_colour_image(dir_) +
                                            " --display ssd1306-128x64 --method fs --repeats 1 --quiet --out " +
                                            (dir_ / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  const auto csv = read_csv(dir_ / "o" / "report.csv");
  ASSERT_EQ(csv.size(), 1u);
  EXPECT_EQ(csv[0].at("levels"), "2");
  EXPECT_EQ(csv[0].count("gaussian_psnr_db_r"), 0u);
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "o" / "report.json"));
  EXPECT_EQ(j["rows"][0]["levels"], 2);
  EXPECT_FALSE(j["rows"][0].contains("component_levels"));
  EXPECT_EQ(j["rows"][0]["errors"].size(), 4u);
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
