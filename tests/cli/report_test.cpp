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

#include "driver/presets.h"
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

// The measure a figure belongs to: gaussian_psnr_db_r → gaussian_psnr_db on a colour
// display; the name itself on a monochrome one.
std::string measure_of(const std::string& name, bool colour) {
  return colour ? name.substr(0, name.rfind('_')) : name;
}

// `report` scores what the display shows, by the same code as the single-run commands: for
// each method, the figures `quantize` (an image) or `demo` (the demo scene) writes for that
// input, method and display equal report.json's exactly and report.csv's to its 8
// significant digits. A monochrome display has four figures whatever it stores (a level
// number, a fixed-point intensity, a grid-voltage DAC code: the light of the stored code,
// not the ideal I_k); a colour display quantizes each channel against its own component's
// levels and has the four per component, and a headline figure per measure that is the
// worst component's. report.csv has one viewing-condition column per measure.
void expect_report_matches_pipeline(ReportCli& t, const fs::path& dir, const std::string& display,
                                    const std::string& image, const std::vector<std::string>& methods,
                                    const std::string& levels, const std::map<std::string, int>& component_levels = {}) {
  const bool colour = !component_levels.empty();
  const std::string tag = fs::path(display).stem().string();
  std::string method_flags;
  for (const std::string& m : methods) method_flags += " --method " + m;
  const fs::path out = dir / ("report-" + tag);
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
    if (colour) {
      EXPECT_EQ(json["rows"][i]["levels"], levels);
      EXPECT_EQ(json["rows"][i]["component_levels"], nlohmann::json(component_levels));
    } else {
      EXPECT_EQ(json["rows"][i]["levels"], std::stoi(levels));
      EXPECT_FALSE(json["rows"][i].contains("component_levels"));
    }

    const fs::path qout = dir / ("pipeline-" + tag + "-" + m);
    const testing::CommandResult q = t.phosphor((image.empty() ? "demo" : "quantize " + image) + " --display " +
                                                display + " --method " + m + " --out " + qout.string());
    ASSERT_EQ(q.exit_code, 0) << q.output << q.error;
    const auto pipeline = nlohmann::json::parse(std::ifstream(qout / "report.json"));
    ASSERT_EQ(pipeline["errors"].size(), colour ? 12u : 4u) << "four figures, for each of r, g, b on colour";
    std::map<std::string, double> reported;
    std::map<std::string, std::string> reported_condition;
    for (const auto& e : json["rows"][i]["errors"]) {
      reported[e["name"].get<std::string>()] = figure_value(e["value"]);
      reported_condition[e["name"].get<std::string>()] = e["viewing_condition"].get<std::string>();
    }
    EXPECT_EQ(reported.size(), colour ? 16u : 4u) << "colour: a headline per measure, then r, g, b";
    for (const auto& e : pipeline["errors"]) {
      const std::string name = e["name"].get<std::string>();
      const std::string condition = e["viewing_condition"].get<std::string>();
      const double want = figure_value(e["value"]);
      ASSERT_TRUE(reported.count(name)) << name;
      EXPECT_DOUBLE_EQ(reported[name], want) << name << " in report.json";
      EXPECT_EQ(reported_condition[name], condition) << name << " in report.json";
      const double in_csv = std::stod(csv[i].at(name));
      if (std::isfinite(want)) {
        EXPECT_NEAR(in_csv, want, 1e-7 * std::abs(want) + 1e-12) << name << " in report.csv";
      } else {
        EXPECT_EQ(in_csv, want) << name << " in report.csv";
      }
      // One condition column per measure: on colour the headline's, which starts with the
      // component's own condition before "; colour component r alone".
      const std::string measure = measure_of(name, colour);
      EXPECT_EQ(csv[i].count(name + "_viewing_condition"), measure == name ? 1u : 0u) << name;
      const std::string& in_csv_condition = csv[i].at(measure + "_viewing_condition");
      EXPECT_EQ(in_csv_condition, reported_condition.at(measure)) << name;
      const std::string base = colour ? condition.substr(0, condition.find("; colour component")) : condition;
      EXPECT_EQ(in_csv_condition.substr(0, base.size()), base) << name;
    }
    if (colour) {
      // The headline the SVG plots: the worst component.
      EXPECT_DOUBLE_EQ(reported.at("gaussian_psnr_db"),
                       std::min({reported.at("gaussian_psnr_db_r"), reported.at("gaussian_psnr_db_g"),
                                 reported.at("gaussian_psnr_db_b")}));
      EXPECT_NE(csv[i].at("gaussian_psnr_db_viewing_condition").find("worst of the colour components r, g, b"),
                std::string::npos);
    }
  }
  if (colour) {
    std::stringstream svg;
    svg << std::ifstream(out / "report.svg").rdbuf();
    EXPECT_NE(svg.str().find("r/g/b " + levels + " levels"), std::string::npos)
        << "the SVG names each component's levels";
  }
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

// Grid-voltage storage: the display shows each level at its 8-bit DAC code's intensity,
// a·(V − V_0)^γ of the rounded voltage, which is not I_k; report and quantize both score that.
TEST_F(ReportCli, ImageOnCrt32GridVoltageMatchesQuantize) {
  expect_report_matches_pipeline(*this, dir_, "crt32-640x480", write_colour_image(dir_), {"fs", "random", "bayer4"},
                                 "32");
}

TEST_F(ReportCli, DemoSceneOnCrt32GridVoltageMatchesDemo) {
  expect_report_matches_pipeline(*this, dir_, "crt32-640x480", "", {"fs"}, "32");
}

// A 12-bit DAC in 16-bit little-endian words.
TEST_F(ReportCli, ImageOnCrt256GridVoltageMatchesQuantize) {
  expect_report_matches_pipeline(*this, dir_, "crt256-1024x768", write_colour_image(dir_), {"sierra-lite"}, "256");
}

// Level numbers: two RAM planes (e-paper) and SSD1306 vertical pages.
TEST_F(ReportCli, ImageOnEpd4LevelNumbersMatchesQuantize) {
  expect_report_matches_pipeline(*this, dir_, "epd4-800x480", write_colour_image(dir_), {"fs", "bayer4"}, "4");
}

TEST_F(ReportCli, DemoSceneOnSsd1306LevelNumbersMatchesDemo) {
  expect_report_matches_pipeline(*this, dir_, "ssd1306-128x64", "", {"fs", "random", "bayer4"}, "2");
}

// A spec file storing I_k as 6-bit fixed point: the display shows round(I_k · 63) / 63.
TEST_F(ReportCli, ImageOnFixedPointIntensitySpecMatchesQuantize) {
  const fs::path spec = dir_ / "fixed6.json";
  std::ofstream(spec) << R"({"name": "fixed6-160x120", "width": 160, "height": 120,
    "levels": {"count": 8, "spacing": "logarithmic", "min_intensity": 0.05},
    "storage": "intensity", "intensity": {"format": "fixed-point", "bits": 6}})";
  expect_report_matches_pipeline(*this, dir_, spec.string(), write_colour_image(dir_), {"fs", "bayer4"}, "8");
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

// The default display (no --display) at its own 640×480, every stage: the demo scene
// shaded, a plain method, a dither matrix and a resolution-expanding cell (its own coarse
// input and reference), the figures, the Pareto front and the three files; fs's figures
// equal `phosphor demo --method fs`'s. One repeat and a method subset keep it near a second in
// release (the whole registry with its DBS passes takes about 40 times as long).
TEST_F(ReportCli, DefaultDisplayRunsEveryStage) {
  const fs::path out = dir_ / "o";
  const testing::CommandResult r =
      phosphor("report --repeats 1 --method fs --method bayer8 --method cell4-expand --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  EXPECT_NE(r.error.find("100%"), std::string::npos) << "progress bar on stderr: " << r.error;
  expect_consistent_report(out);
  const auto j = nlohmann::json::parse(std::ifstream(out / "report.json"));
  EXPECT_EQ(j["display"]["name"], kDefaultDisplay);
  EXPECT_EQ(j["frame"]["width"], 640);
  EXPECT_EQ(j["frame"]["height"], 480);
  EXPECT_EQ(j["preparation"][0]["name"], "shade");
  ASSERT_EQ(j["rows"].size(), 3u);
  bool front = false;
  for (const auto& row : j["rows"]) {
    EXPECT_EQ(row["levels"], 2);
    ASSERT_EQ(row["errors"].size(), 4u) << row["method"];
    for (const auto& e : row["errors"]) EXPECT_TRUE(std::isfinite(figure_value(e["value"]))) << e;
    front = front || row["pareto"].get<bool>();
  }
  EXPECT_TRUE(front);
  std::set<std::string> skipped;
  for (const auto& s : j["skipped"]) skipped.insert(s["what"].get<std::string>());
  EXPECT_TRUE(skipped.count("quantize threshold")) << "methods not named are listed as skipped";
  EXPECT_TRUE(skipped.count("shade light_samples"));

  const testing::CommandResult d = phosphor("demo --method fs --out " + (dir_ / "demo").string());
  ASSERT_EQ(d.exit_code, 0) << d.output << d.error;
  const auto demo = nlohmann::json::parse(std::ifstream(dir_ / "demo" / "report.json"));
  ASSERT_EQ(demo["display"]["name"], kDefaultDisplay);
  std::map<std::string, double> reported;
  for (const auto& row : j["rows"]) {
    if (row["method"] != "fs") continue;
    for (const auto& e : row["errors"]) reported[e["name"].get<std::string>()] = figure_value(e["value"]);
  }
  ASSERT_EQ(demo["errors"].size(), 4u);
  for (const auto& e : demo["errors"]) {
    EXPECT_DOUBLE_EQ(reported.at(e["name"].get<std::string>()), figure_value(e["value"])) << e["name"];
  }
}

// --primary tone_bias ranks by |bias|, the SVG plots |tone_bias|: a row is on the front
// exactly when no other row is at least as fast with a bias at least as near 0 (and
// better in one). The demo scene's methods have biases of both signs (atkinson's is
// large and negative, which ranked best when the front was ranked by −bias).
TEST_F(ReportCli, PrimaryToneBiasRanksByMagnitude) {
  const fs::path out = dir_ / "o";
  const testing::CommandResult r = phosphor("report --display ssd1306-128x64 --primary tone_bias --repeats 1 --quiet --out " +
                                            out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output << r.error;
  expect_consistent_report(out);
  const auto j = nlohmann::json::parse(std::ifstream(out / "report.json"));
  EXPECT_EQ(j["primary_figure"]["name"], "tone_bias");
  EXPECT_EQ(j["primary_figure"]["ranked_by"], "magnitude");
  struct Point {
    std::string method;
    double bias, ms;
    bool pareto;
  };
  std::vector<Point> points;
  for (const auto& row : j["rows"]) {
    for (const auto& e : row["errors"]) {
      if (e["name"] == "tone_bias") {
        points.push_back({row["method"].get<std::string>(), figure_value(e["value"]),
                          row["time_ms"]["median"].get<double>(), row["pareto"].get<bool>()});
      }
    }
  }
  ASSERT_GT(points.size(), 10u);
  bool negative = false, positive = false;
  for (const Point& p : points) {
    negative = negative || p.bias < 0;
    positive = positive || p.bias > 0;
    bool dominated = false;
    for (const Point& q : points) {
      const double vq = std::abs(q.bias), vp = std::abs(p.bias);
      dominated = dominated || (q.ms <= p.ms && vq <= vp && (q.ms < p.ms || vq < vp));
    }
    EXPECT_EQ(p.pareto, !dominated) << p.method << " bias " << p.bias << " at " << p.ms << " ms";
  }
  EXPECT_TRUE(negative && positive) << "the check needs biases of both signs";
  std::stringstream svg;
  svg << std::ifstream(out / "report.svg").rdbuf();
  EXPECT_NE(svg.str().find("|tone_bias|"), std::string::npos) << "the SVG plots the magnitude";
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
