// `phosphor report`: every method that applies to a display, and every setting that trades
// run time for error, each run several times on the same input; one row per point with its
// error figures (each with its viewing condition), its run-time median and spread, and
// whether it lies on the error/time Pareto front. The files are written by report_files.h.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/frame.h"
#include "host/metrics/error_metrics.h"
#include "host/quantize/quantizer.h"
#include "host/shade/scene.h"
#include "tools/phosphor/pipeline.h"

namespace phosphor::cli::report {

// One value of a setting, as text so that the CSV, JSON and SVG print it unchanged.
struct Setting {
  std::string name;
  std::string value;
  bool operator==(const Setting&) const = default;
};

// A knob that trades run time for error, as data: the report runs once per value. Adding
// a knob is adding one entry to quality_knobs(); nothing else changes.
//   quantize knobs act on every method whose Method::knob names them (dbs_passes);
//   shade knobs act on the scene's lights, and their rows are measured against the same
//   scene rendered once with the knob at `reference` (the converged setting).
struct Knob {
  std::string stage;  // "quantize" or "shade"
  std::string name;   // e.g. "dbs_passes", "light_samples"
  std::vector<std::string> values;
  std::string reference;   // shade: the converged value
  std::string applies_to;  // shade: what in a scene it changes, for the skipped list
  std::function<void(quantize::Options&, const std::string&)> apply_quantize;
  // Sets the value on everything in the scene it concerns; returns how many lights changed
  // (0: the scene has nothing this knob acts on).
  std::function<int(shade::Scene&, const std::string&)> apply_scene;
};

// The knobs this build knows.
const std::vector<Knob>& quality_knobs();

// One point to measure.
struct Variant {
  std::string stage;
  std::string method;
  std::vector<Setting> settings;
  std::string label() const;  // "method" or "method passes=4"
};

// An error figure of a quantizer row: the definition lives in host/metrics; this names it
// and says whether a higher value is better (PSNR, SSIM) or a smaller magnitude is (bias,
// RMSE: a signed figure is ranked, plotted and compared across components by |value|).
struct MetricDef {
  std::string name;
  bool higher_is_better = true;
};
// The figures a quantizer row carries, in CSV order, the first being the one the SVG plots
// unless ReportOptions::primary names another: gaussian_psnr_db, hvs_psnr_db (Näsänen,
// S = 3000), ssim_hvs, tone_bias. They are computed by one DisplayFigures per input (the
// original's filtered forms once), each displayed frame filtered once. On a colour display
// a row carries these four as its worst colour component has them (worst_component), then
// the same four for each component (gaussian_psnr_db_r, …, tone_bias_b), as `quantize`
// reports them.
const std::vector<MetricDef>& quantizer_metrics();

// The figures a shading row carries: intensity.pfm against the converged render, per
// pixel in linear light (RMSE, and PSNR with peak 1 = the display's I_max); on a colour
// display per component too, as for quantizer rows.
inline constexpr const char* kShadeFigure = "shade_psnr_db";
const std::vector<MetricDef>& shading_metrics();
std::vector<metrics::Figure> shading_figures(const Frame<float>& rendered, const Frame<float>& reference,
                                             const std::string& reference_setting,
                                             const DisplaySpec& display);

// One headline figure per figure of `defs` for a point measured per colour component: the
// value of the component that does worst (the lowest where higher is better, otherwise the
// largest in magnitude), the viewing condition saying so. `per_channel` holds each
// channel's figures under their plain names.
std::vector<metrics::Figure> worst_component(const std::vector<std::vector<metrics::Figure>>& per_channel,
                                             const std::vector<MetricDef>& defs, const DisplaySpec& display);

struct Timing {
  std::vector<double> milliseconds;  // every run, in order
  double median_ms = 0.0;
  double min_ms = 0.0;
  double max_ms = 0.0;
  // Median absolute deviation over the median: the spread that one slow run does not
  // dominate.
  double mad_ms = 0.0;
};
Timing summarize(std::vector<double> milliseconds);

struct Row {
  Variant variant;
  // Levels of each channel quantized: the display's, or each colour component's (r, g, b);
  // empty for shading rows (nothing is quantized).
  std::vector<int> levels;
  std::vector<metrics::Figure> figures;
  Timing timing;
  double megapixels_per_second = 0.0;
  int threads = 1;
  bool pareto = false;
  std::string note;  // e.g. "output identical across runs"
};

struct Skipped {
  std::string what;
  std::string why;
};

struct ReportOptions {
  DisplaySpec display;
  int repeats = 5;
  int threads = 1;
  uint64_t seed = 1;
  std::vector<std::string> only_methods;  // empty: every applicable method
  std::string primary;                    // figure the SVG plots; empty: the first metric
  bool progress = true;                   // progress bar on stderr
};

struct ReportResult {
  std::string source;
  DisplaySpec display;
  int width = 0, height = 0;  // of the frame every method ran on
  int repeats = 0;
  int threads = 1;
  std::string primary_figure;  // what the quantizer rows are plotted and ranked by
  bool primary_higher_is_better = true;
  std::vector<Row> rows;
  std::vector<Skipped> skipped;
  std::vector<StageRecord> preparation;  // shading or loading the input, once
  quantize::InputStats input_stats;
  std::string cpu;
};

// Which points a display gets: every registered method (or those named) and each knob
// value; with a scene, each shading knob value that acts on it.
std::vector<Variant> plan(const ReportOptions& options, std::vector<Skipped>& skipped,
                          const shade::Scene* scene = nullptr);

// Among the rows that carry `figure`, marks those no other such row beats on both time
// and the figure; rows without it are left as they are (shading and quantizer rows are
// ranked apart, each by its own figure). A figure where lower is better (tone_bias,
// shade_rmse) ranks by its magnitude: the bias nearest 0 is the best.
void mark_pareto(std::vector<Row>& rows, const std::string& figure, bool higher_is_better);

// Shades or loads the input, then runs and measures every variant.
ReportResult run_report(const PipelineInput& input, const ReportOptions& options);

}  // namespace phosphor::cli::report
