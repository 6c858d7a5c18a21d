#include "tools/phosphor/report_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "driver/presets.h"
#include "host/shade/scene.h"
#include "tests/cli/svg_text_bounds.h"
#include "tools/phosphor/report_files.h"

namespace phosphor::cli::report {
namespace {

Row row(const std::string& method, double psnr, double ms) {
  Row r;
  r.variant = {"quantize", method, {}};
  r.levels = {2};
  r.figures = {{"gaussian_psnr_db", psnr, "gaussian blur sigma=1.00 px, linear light, peak 1"},
               {"tone_bias", 0.01, "none: whole-image mean of linear intensity"}};
  r.timing = summarize({ms, ms * 1.1, ms * 0.9});
  return r;
}

TEST(ReportSummary, MedianSpreadAndMad) {
  const Timing t = summarize({5.0, 1.0, 3.0, 100.0});
  EXPECT_DOUBLE_EQ(t.median_ms, 4.0);
  EXPECT_DOUBLE_EQ(t.min_ms, 1.0);
  EXPECT_DOUBLE_EQ(t.max_ms, 100.0);
  // deviations 1, 3, 1, 96 → median 2: one slow run does not dominate the spread.
  EXPECT_DOUBLE_EQ(t.mad_ms, 2.0);
}

TEST(ReportPareto, MarksOnlyPointsNothingBeatsOnBothAxes) {
  std::vector<Row> rows = {row("fast-poor", 20, 1), row("slow-good", 30, 10),
                           row("dominated", 19, 5), row("middle", 25, 4), row("equal-slower", 25, 6)};
  mark_pareto(rows, "gaussian_psnr_db", true);
  EXPECT_TRUE(rows[0].pareto);
  EXPECT_TRUE(rows[1].pareto);
  EXPECT_FALSE(rows[2].pareto);
  EXPECT_TRUE(rows[3].pareto);
  EXPECT_FALSE(rows[4].pareto);  // same error as "middle" but slower
}

TEST(ReportPareto, LowerIsBetterFigures) {
  std::vector<Row> rows = {row("a", 1, 1), row("b", 2, 2)};
  mark_pareto(rows, "gaussian_psnr_db", false);  // pretend the figure is an error: lower wins
  EXPECT_TRUE(rows[0].pareto);
  EXPECT_FALSE(rows[1].pareto);
}

// A tone bias is an error's size whatever its sign: the front ranks it by |bias|, so a
// large negative bias is the worst, not the best.
TEST(ReportPareto, ToneBiasRanksByMagnitude) {
  auto biased = [](const std::string& method, double bias, double ms) {
    Row r = row(method, 30, ms);
    r.figures[1].value = bias;
    return r;
  };
  std::vector<Row> rows = {biased("fast-far-below", -0.05, 1), biased("near", 0.001, 2),
                           biased("nearer", -0.0005, 3), biased("slow-above", 0.02, 4),
                           biased("slow-far-below", -0.04, 5)};
  mark_pareto(rows, "tone_bias", false);
  EXPECT_TRUE(rows[0].pareto);   // the fastest
  EXPECT_TRUE(rows[1].pareto);   // nearer 0 than anything faster
  EXPECT_TRUE(rows[2].pareto);   // the nearest 0
  EXPECT_FALSE(rows[3].pareto);  // "near" is faster and nearer 0
  EXPECT_FALSE(rows[4].pareto);  // a large negative bias ranks worse, not better
}

ReportResult sample_result() {
  ReportResult r;
  r.source = "test \"chart\", v1";
  r.display = find_display_preset(kDefaultDisplay);
  r.width = 64;
  r.height = 48;
  r.repeats = 3;
  r.primary_figure = "gaussian_psnr_db";
  r.rows = {row("fast-poor", 20, 1), row("slow-good", 30, 10), row("dominated", 19, 5)};
  r.rows[1].variant.settings = {{"passes", "4"}};
  r.skipped = {{"shading", "input is an image"}};
  mark_pareto(r.rows, r.primary_figure, true);
  return r;
}

TEST(ReportFiles, CsvHasOneLinePerPointAndEveryFigureWithItsCondition) {
  const std::string csv = to_csv(sample_result());
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl; (nl = csv.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(csv.substr(start, nl - start));
  }
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[0].find("gaussian_psnr_db,gaussian_psnr_db_viewing_condition"), std::string::npos);
  EXPECT_NE(lines[0].find("time_median_ms"), std::string::npos);
  EXPECT_NE(lines[0].find("mpx_per_s,threads,pareto"), std::string::npos);
  // The viewing condition holds a comma, so it is quoted.
  EXPECT_NE(lines[1].find("\"gaussian blur sigma=1.00 px, linear light, peak 1\""), std::string::npos);
  EXPECT_NE(lines[2].find("passes=4"), std::string::npos);
  EXPECT_EQ(lines[3].substr(lines[3].size() - 2), "no");
}

TEST(ReportFiles, JsonSaysWhatWasSkippedAndKeepsEveryRun) {
  const auto j = nlohmann::json::parse(to_json(sample_result()));
  EXPECT_EQ(j["display"]["levels"], 2);
  EXPECT_EQ(j["display"]["level_intensity"].size(), 2u);
  ASSERT_EQ(j["rows"].size(), 3u);
  EXPECT_EQ(j["rows"][1]["parameters"]["passes"], "4");
  EXPECT_EQ(j["rows"][0]["time_ms"]["runs"].size(), 3u);
  EXPECT_EQ(j["rows"][0]["errors"][0]["viewing_condition"],
            "gaussian blur sigma=1.00 px, linear light, peak 1");
  EXPECT_TRUE(j["rows"][0]["pareto"].get<bool>());
  EXPECT_FALSE(j["rows"][2]["pareto"].get<bool>());
  EXPECT_EQ(j["skipped"][0]["what"], "shading");
}

TEST(ReportFiles, SvgDrawsEveryPointLabelsItAndMarksTheFront) {
  const std::string svg = to_svg(sample_result());
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t p = svg.find(what); p != std::string::npos; p = svg.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count("<circle"), 3u + 2u);  // three points and two legend markers
  EXPECT_EQ(count("<polyline"), 1u);     // the front
  for (const char* label : {">fast-poor<", ">slow-good passes=4<", ">dominated<"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
  EXPECT_NE(svg.find("test &quot;chart&quot;, v1"), std::string::npos);  // escaped source name
  EXPECT_NE(svg.find("log scale"), std::string::npos);
  EXPECT_NE(svg.find("viewing condition"), std::string::npos);
  testing::expect_text_inside_panels(svg);
}

TEST(ReportFiles, EstimatedTextWidthGrowsWithTheGlyphs) {
  EXPECT_GT(estimated_text_width("mmmm", 12), estimated_text_width("iiii", 12));
  EXPECT_GT(estimated_text_width("fs", 12, true), estimated_text_width("fs", 12));
  EXPECT_DOUBLE_EQ(estimated_text_width("ab", 24), 2 * estimated_text_width("ab", 12));
  // One UTF-8 character counts once, however many bytes it takes.
  EXPECT_LT(estimated_text_width("µs", 12), estimated_text_width("xxxs", 12));
}

// Long viewing conditions, long method names and many front points: the SVG grows and
// wraps so that no text runs past its panel or the picture.
TEST(ReportFiles, SvgTextStaysInsideItsPanels) {
  ReportResult r = sample_result();
  r.source = "a/rather/long/path/to/an/input/image/with/a/name/that/goes/on/and/on/and/on/and/on/chart.png";
  const std::string long_condition =
      "none: intensity.pfm against the scene rendered with shadow_map_size=2048 (others as in the scene), "
      "per pixel, linear light, unsaturated, peak 1, and a few more words to make it longer than any panel";
  for (int i = 0; i < 12; ++i) {
    Row shade;
    shade.variant = {"shade", "render", {{"shadow_map_size_with_a_long_name", std::to_string(128 << i)}}};
    shade.figures = {{kShadeFigure, 30.0 + i, long_condition}, {"shade_rmse", 0.1 / (i + 1), long_condition}};
    shade.timing = summarize({1000.0 + 100 * i});
    shade.pareto = true;
    r.rows.push_back(shade);
  }
  for (int i = 0; i < 40; ++i) {
    Row q = row("a-method-with-a-long-name-number-" + std::to_string(i), 20 + (i % 7) * 0.01, 1.0 + (i % 5) * 0.001);
    q.figures[0].viewing_condition = long_condition;
    r.rows.push_back(q);
  }
  mark_pareto(r.rows, r.primary_figure, true);
  const std::string svg = to_svg(r);
  EXPECT_GT(testing::expect_text_inside_panels(svg), 100u);
  // Every point still names its method, beside it or through a numbered key.
  for (const Row& row : r.rows) {
    const std::string label = row.variant.label();
    EXPECT_TRUE(svg.find(">" + label + "<") != std::string::npos ||
                svg.find(" " + label + ";") != std::string::npos || svg.find(" " + label + "<") != std::string::npos ||
                svg.find("\u00a0" + label) != std::string::npos || svg.find(" " + label) != std::string::npos)
        << label;
  }
}

TEST(ReportRun, MeasuresEveryRegisteredMethodOnTheDemoScene) {
  PipelineInput in;
  in.scene = shade::default_scene();
  in.source_name = "demo";
  ReportOptions o;
  o.display = find_display_preset(kDefaultDisplay);
  o.display.width = 64;  // small frame: this checks the bookkeeping, not the speed
  o.display.height = 48;
  o.repeats = 2;
  o.progress = false;
  const ReportResult r = run_report(in, o);
  // One row per method, and one per value of the knob a method honours (DBS passes).
  size_t expected = 0, dbs_rows = 0;
  for (const quantize::Method& m : quantize::methods()) {
    size_t rows = 1;
    for (const Knob& k : quality_knobs()) {
      if (k.stage == "quantize" && !m.knob.empty() && k.name == m.knob) rows = k.values.size();
    }
    expected += rows;
  }
  ASSERT_EQ(r.rows.size(), expected);
  size_t on_front = 0;
  for (const Row& row : r.rows) {
    EXPECT_EQ(row.variant.stage, "quantize");
    EXPECT_EQ(row.timing.milliseconds.size(), 2u);
    EXPECT_GT(row.timing.median_ms, 0.0);
    ASSERT_EQ(row.figures.size(), quantizer_metrics().size());
    for (size_t i = 0; i < row.figures.size(); ++i) {
      EXPECT_EQ(row.figures[i].name, quantizer_metrics()[i].name);
      EXPECT_FALSE(std::isnan(row.figures[i].value)) << row.variant.label() << " " << row.figures[i].name;
    }
    EXPECT_NE(row.figures[1].viewing_condition.find("S = 3000"), std::string::npos);  // HVS-PSNR declares S
    if (!row.variant.settings.empty() && row.variant.settings[0].name == "dbs_passes") ++dbs_rows;
    on_front += row.pareto;
  }
  EXPECT_EQ(dbs_rows, 4u);
  EXPECT_GE(on_front, 1u);
  EXPECT_EQ(r.preparation.front().name, "shade");
  // The demo scene has one point light without shadows: both shading knobs say why they are not measured.
  size_t shade_skips = 0;
  for (const Skipped& s : r.skipped) shade_skips += s.what.rfind("shade ", 0) == 0 && s.why.find("the scene has no") == 0;
  EXPECT_EQ(shade_skips, 2u);
}

TEST(ReportRun, ShadingKnobsAreMeasuredAgainstAConvergedRenderOfTheSameScene) {
  shade::Scene scene = shade::default_scene();
  scene.spheres[0].triangles = 320;  // small: the reference builds shadow volumes per light sample
  shade::Light area;
  area.kind = shade::Light::Kind::kRectangle;
  area.position = {-1.5, 3.0, 1.5};
  area.edge_u = {1.2, 0.0, 0.0};
  area.edge_v = {0.0, 0.0, 1.2};
  area.intensity = shade::Rgb{2.0};
  area.shadow = shade::ShadowKind::kPolyhedra;
  shade::Light sun;
  sun.kind = shade::Light::Kind::kDirectional;
  sun.direction = {-0.4, -1.0, -0.3};
  sun.intensity = shade::Rgb{0.6};
  sun.shadow = shade::ShadowKind::kMap;
  scene.lights = {area, sun};
  PipelineInput in;
  in.scene = scene;
  in.source_name = "area and sun";
  ReportOptions o;
  o.display = find_display_preset(kDefaultDisplay);
  o.display.width = 40;
  o.display.height = 32;
  o.repeats = 2;
  o.progress = false;
  const ReportResult r = run_report(in, o);
  std::map<std::string, std::vector<const Row*>> by_knob;
  for (const Row& row : r.rows) {
    if (row.variant.stage != "shade") continue;
    ASSERT_EQ(row.variant.settings.size(), 1u);
    by_knob[row.variant.settings[0].name].push_back(&row);
    ASSERT_EQ(row.figures.size(), 2u);
    EXPECT_EQ(row.figures[0].name, kShadeFigure);
    EXPECT_EQ(row.figures[1].name, "shade_rmse");
    EXPECT_NE(row.figures[0].viewing_condition.find("linear light"), std::string::npos);
    EXPECT_NE(row.figures[0].viewing_condition.find("rendered with " + row.variant.settings[0].name + "="),
              std::string::npos)
        << row.figures[0].viewing_condition;
    EXPECT_EQ(row.timing.milliseconds.size(), 2u);
    EXPECT_EQ(row.note, "output identical across runs");
  }
  ASSERT_EQ(by_knob.size(), 2u);
  for (const auto& [name, rows] : by_knob) {
    ASSERT_EQ(rows.size(), 4u) << name;
    // More samples / texels: closer to the converged render.
    EXPECT_LT(rows.back()->figures[1].value, rows.front()->figures[1].value) << name;
    EXPECT_GT(rows.front()->figures[1].value, 0.0) << name;
    size_t front = 0;
    for (const Row* row : rows) front += row->pareto;
    EXPECT_GE(front, 1u) << name;
  }
  size_t references = 0;
  for (const StageRecord& p : r.preparation) references += p.name.rfind("shade reference ", 0) == 0;
  EXPECT_EQ(references, 2u);
  // The SVG draws the shading settings in their own panel, each knob as a curve.
  const std::string svg = to_svg(r);
  EXPECT_NE(svg.find("Shading setting light_samples"), std::string::npos);
  EXPECT_NE(svg.find("Shading setting shadow_map_size"), std::string::npos);
  EXPECT_NE(svg.find(">render light_samples=64<"), std::string::npos);
  EXPECT_NE(svg.find("<title>render shadow_map_size</title>"), std::string::npos);
  EXPECT_NE(svg.find("<title>dbs dbs_passes</title>"), std::string::npos);
  testing::expect_text_inside_panels(svg);
}

TEST(ReportWorstComponent, LowestWhereHigherIsBetterLargestMagnitudeOtherwise) {
  const DisplaySpec d = find_display_preset("rgb565-320x240");
  const std::vector<std::vector<metrics::Figure>> per_channel = {
      {{"psnr", 40.0, "c"}, {"bias", 0.002, "c"}},
      {{"psnr", 38.0, "c"}, {"bias", -0.003, "c"}},
      {{"psnr", 41.0, "c"}, {"bias", 0.001, "c"}}};
  const auto worst = worst_component(per_channel, {{"psnr", true}, {"bias", false}}, d);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0].name, "psnr");
  EXPECT_EQ(worst[0].value, 38.0);
  EXPECT_EQ(worst[1].name, "bias");
  EXPECT_EQ(worst[1].value, -0.003);  // the largest in magnitude, sign kept
  EXPECT_NE(worst[0].viewing_condition.find("c; the worst of the colour components r, g, b"), std::string::npos);
  // A NaN in one component is not hidden by the others.
  const auto with_nan = worst_component({{{"psnr", 40.0, "c"}}, {{"psnr", std::nan(""), "c"}}, {{"psnr", 30.0, "c"}}},
                                        {{"psnr", true}}, d);
  EXPECT_TRUE(std::isnan(with_nan[0].value));
}

// On a colour display the scene is shaded in r, g, b, each channel quantized against its
// own component's levels, and both quantizer and shading rows carry every component.
TEST(ReportRun, ColourDisplayMeasuresEveryComponent) {
  shade::Scene scene = shade::default_scene();
  scene.spheres[0].triangles = 320;
  shade::Light sun;
  sun.kind = shade::Light::Kind::kDirectional;
  sun.direction = {-0.4, -1.0, -0.3};
  sun.intensity = shade::Rgb{0.9, 0.5, 0.2};  // the channels differ
  sun.shadow = shade::ShadowKind::kMap;
  scene.lights = {sun};
  PipelineInput in;
  in.scene = scene;
  in.source_name = "coloured sun";
  ReportOptions o;
  o.display = find_display_preset("rgb565-320x240");
  o.display.width = 40;
  o.display.height = 32;
  o.repeats = 1;
  o.progress = false;
  const ReportResult r = run_report(in, o);
  size_t quantizer_rows = 0, shading_rows = 0;
  for (const Row& row : r.rows) {
    std::map<std::string, double> f;
    for (const auto& fig : row.figures) f[fig.name] = fig.value;
    if (row.variant.stage == "quantize") {
      ++quantizer_rows;
      EXPECT_EQ(row.levels, (std::vector<int>{32, 64, 32})) << row.variant.label();
      ASSERT_EQ(row.figures.size(), 4u + 12u) << row.variant.label();
      EXPECT_EQ(f.at("hvs_psnr_db"), std::min({f.at("hvs_psnr_db_r"), f.at("hvs_psnr_db_g"), f.at("hvs_psnr_db_b")}));
    } else {
      ++shading_rows;
      EXPECT_TRUE(row.levels.empty());
      ASSERT_EQ(row.figures.size(), 2u + 6u) << row.variant.label();
      EXPECT_EQ(f.at(kShadeFigure), std::min({f.at("shade_psnr_db_r"), f.at("shade_psnr_db_g"), f.at("shade_psnr_db_b")}));
      EXPECT_EQ(f.at("shade_rmse"), std::max({f.at("shade_rmse_r"), f.at("shade_rmse_g"), f.at("shade_rmse_b")}));
      EXPECT_NE(f.at("shade_rmse_r"), f.at("shade_rmse_b")) << "r, g and b are rendered apart";
    }
  }
  EXPECT_GT(quantizer_rows, 0u);
  EXPECT_EQ(shading_rows, 4u);  // shadow_map_size; the scene has no distributed light
  // report.csv: one viewing-condition column per measure, none per component (report.json
  // keeps each figure's own).
  const std::string csv = to_csv(r);
  const std::string header = csv.substr(0, csv.find('\n'));
  size_t conditions = 0;
  for (size_t p = header.find("_viewing_condition"); p != std::string::npos; p = header.find("_viewing_condition", p + 1)) {
    ++conditions;
  }
  EXPECT_EQ(conditions, quantizer_metrics().size() + shading_metrics().size()) << header;
  for (const auto* defs : {&quantizer_metrics(), &shading_metrics()}) {
    for (const MetricDef& m : *defs) {
      EXPECT_NE(header.find("," + m.name + "," + m.name + "_viewing_condition,"), std::string::npos) << m.name;
      for (const char* c : {"_r,", "_g,", "_b,"}) {
        EXPECT_NE(header.find("," + m.name + c), std::string::npos) << m.name << c << " in " << header;
      }
    }
  }
  const auto j = nlohmann::json::parse(to_json(r));
  EXPECT_EQ(j["rows"][0]["levels"], "32/64/32");
  EXPECT_EQ(j["rows"][0]["component_levels"]["g"], 64);
  const std::string svg = to_svg(r);
  EXPECT_NE(svg.find("r/g/b 32/64/32 levels"), std::string::npos);
  testing::expect_text_inside_panels(svg);
}

TEST(ReportRun, UnknownMethodOrFigureIsAClearError) {
  PipelineInput in;
  in.scene = shade::default_scene();
  ReportOptions o;
  o.display = find_display_preset(kDefaultDisplay);
  o.progress = false;
  o.only_methods = {"no-such-method"};
  EXPECT_THROW(run_report(in, o), Error);
  o.only_methods = {};
  o.primary = "no-such-figure";
  o.display.width = 8;
  o.display.height = 8;
  try {
    run_report(in, o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gaussian_psnr_db"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace phosphor::cli::report
