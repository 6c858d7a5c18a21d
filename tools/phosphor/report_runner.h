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
#include "tools/phosphor/pipeline.h"

namespace phosphor::cli::report {

// One value of a setting, as text so that the CSV, JSON and SVG print it unchanged.
struct Setting {
  std::string name;
  std::string value;
  bool operator==(const Setting&) const = default;
};

// A knob that trades run time for error, as data: the report runs the method once per
// value. Adding a knob is adding one entry to quality_knobs(); nothing else changes.
struct Knob {
  std::string stage;   // "quantize" or "shade"
  std::string method;  // the quantizer method (or shading configuration) it belongs to
  std::string name;    // e.g. "passes"
  std::vector<std::string> values;
  // Applies one value to the options the method runs with.
  std::function<void(quantize::Options&, const std::string&)> apply;
};

// The knobs this build knows (empty entries are never listed).
const std::vector<Knob>& quality_knobs();

// One point to measure.
struct Variant {
  std::string stage;
  std::string method;
  std::vector<Setting> settings;
  std::string label() const;  // "method" or "method passes=4"
};

// An error figure computed by the report: the definition lives in host/metrics; this names
// it and says whether a higher value is better (PSNR) or worse (bias, RMSE).
struct MetricDef {
  std::string name;
  bool higher_is_better = true;
  std::function<metrics::Figure(const Frame<float>& original, const Frame<float>& displayed,
                                const LevelTable& table)>
      compute;
};
// The figures a quantizer row carries, the first being the one the SVG plots unless
// ReportOptions::primary names another.
const std::vector<MetricDef>& quantizer_metrics();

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
  int levels = 0;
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
  std::string primary_figure;
  bool primary_higher_is_better = true;
  std::vector<Row> rows;
  std::vector<Skipped> skipped;
  std::vector<StageRecord> preparation;  // shading or loading the input, once
  quantize::InputStats input_stats;
  std::string cpu;
};

// Which points a display gets: every registered method (or those named) and each knob value.
std::vector<Variant> plan(const ReportOptions& options, std::vector<Skipped>& skipped);

// Marks the rows no other row beats on both time and the primary figure.
void mark_pareto(std::vector<Row>& rows, const std::string& figure, bool higher_is_better);

// Shades or loads the input, then runs and measures every variant.
ReportResult run_report(const PipelineInput& input, const ReportOptions& options);

}  // namespace phosphor::cli::report
