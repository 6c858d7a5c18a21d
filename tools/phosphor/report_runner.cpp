#include "tools/phosphor/report_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "driver/error.h"
#include "host/shade/renderer.h"
#include "io/image_io.h"

namespace phosphor::cli::report {

const std::vector<Knob>& quality_knobs() {
  // No quantizer method on this build has a setting that trades time for error; a method
  // that gains one (DBS passes) is measured at each value by adding its entry here.
  static const std::vector<Knob> knobs;
  return knobs;
}

std::string Variant::label() const {
  std::string s = method;
  for (const Setting& p : settings) s += " " + p.name + "=" + p.value;
  return s;
}

const std::vector<MetricDef>& quantizer_metrics() {
  static const std::vector<MetricDef> defs = {
      {"gaussian_psnr_db", true,
       [](const Frame<float>& o, const Frame<float>& d, const LevelTable& t) {
         return metrics::gaussian_psnr(o, d, t, 1.0);
       }},
      {"tone_bias", false,
       [](const Frame<float>& o, const Frame<float>& d, const LevelTable& t) {
         return metrics::tone_bias(o, d, t);
       }},
  };
  return defs;
}

Timing summarize(std::vector<double> ms) {
  Timing t;
  t.milliseconds = ms;
  if (ms.empty()) return t;
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  t.median_ms = median(ms);
  t.min_ms = *std::min_element(ms.begin(), ms.end());
  t.max_ms = *std::max_element(ms.begin(), ms.end());
  std::vector<double> dev;
  for (double v : ms) dev.push_back(std::abs(v - t.median_ms));
  t.mad_ms = median(dev);
  return t;
}

std::vector<Variant> plan(const ReportOptions& o, std::vector<Skipped>& skipped) {
  for (const std::string& name : o.only_methods) quantize::find_method(name);  // names it if unknown
  std::vector<Variant> out;
  for (const quantize::Method& m : quantize::methods()) {
    if (!o.only_methods.empty() &&
        std::find(o.only_methods.begin(), o.only_methods.end(), m.name) == o.only_methods.end()) {
      skipped.push_back({"quantize " + m.name, "not named by --method"});
      continue;
    }
    bool has_knob = false;
    for (const Knob& k : quality_knobs()) {
      if (k.stage != "quantize" || k.method != m.name) continue;
      has_knob = true;
      for (const std::string& v : k.values) out.push_back({"quantize", m.name, {{k.name, v}}});
    }
    if (!has_knob) out.push_back({"quantize", m.name, {}});
  }
  return out;
}

void mark_pareto(std::vector<Row>& rows, const std::string& figure, bool higher_is_better) {
  auto value = [&](const Row& r, double& v) {
    for (const auto& f : r.figures) {
      if (f.name == figure && !std::isnan(f.value)) {
        v = higher_is_better ? f.value : -f.value;  // larger is better from here on
        return true;
      }
    }
    return false;
  };
  for (Row& r : rows) {
    double vr;
    r.pareto = value(r, vr);
    if (!r.pareto) continue;
    for (const Row& q : rows) {
      double vq;
      if (&q == &r || !value(q, vq)) continue;
      const double tq = q.timing.median_ms, tr = r.timing.median_ms;
      if (tq <= tr && vq >= vr && (tq < tr || vq > vr)) {
        r.pareto = false;
        break;
      }
    }
  }
}

namespace {

using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

// A progress bar on stderr: redrawn in place on a terminal, one line per point otherwise
// (so logs stay readable).
class Progress {
 public:
  Progress(bool enabled, int total)
      : enabled_(enabled), tty_(enabled && isatty(STDERR_FILENO)), total_(std::max(total, 1)) {}
  // `point` names what is measured, `detail` the run within it.
  void step(const std::string& point, const std::string& detail = {}) {
    ++done_;
    const std::string what = detail.empty() ? point : point + " (" + detail + ")";
    if (!enabled_) return;
    constexpr int kWidth = 30;
    const int filled = kWidth * done_ / total_;
    if (tty_) {
      std::fprintf(stderr, "\r[%.*s%*s] %3d%% %-40.40s", filled, "##############################",
                   kWidth - filled, "", 100 * done_ / total_, what.c_str());
      if (done_ == total_) std::fputc('\n', stderr);
    } else if (point != last_) {
      std::fprintf(stderr, "[%.*s%*s] %3d%% %s\n", filled, "##############################",
                   kWidth - filled, "", 100 * done_ / total_, point.c_str());
      last_ = point;
    }
    std::fflush(stderr);
  }
  void finish() {
    if (!enabled_) return;
    if (tty_ && done_ < total_) std::fputc('\n', stderr);
    if (!tty_) std::fprintf(stderr, "[##############################] 100%% done\n");
  }

 private:
  bool enabled_, tty_;
  int total_;
  int done_ = 0;
  std::string last_;
};

}  // namespace

ReportResult run_report(const PipelineInput& in, const ReportOptions& o) {
  validate(o.display);
  if (o.repeats < 1 || o.repeats > 1000) {
    throw Error(ErrorCode::kInvalidInput, "--repeats " + std::to_string(o.repeats) +
                                              " is outside 1..1000; use e.g. --repeats 5");
  }
  if (o.threads < 1 || o.threads > 256) {
    throw Error(ErrorCode::kInvalidInput, "--threads " + std::to_string(o.threads) +
                                              " is outside 1..256");
  }
  const DisplaySpec& d = o.display;
  ReportResult r;
  r.source = in.source_name;
  r.display = d;
  r.repeats = o.repeats;
  r.threads = o.threads;
  r.cpu = cpu_model();
  const std::vector<Variant> variants = plan(o, r.skipped);
  const bool scene = in.scene.has_value();
  Progress progress(o.progress, (scene ? o.repeats : 1) + static_cast<int>(variants.size()) * o.repeats);

  // The input every method sees: the shaded frame (timed over the same repeats) or the
  // decoded image fitted to the display.
  Frame<float> linear;
  if (scene) {
    std::vector<double> ms;
    for (int i = 0; i < o.repeats; ++i) {
      const auto start = Clock::now();
      linear = shade::render(*in.scene, d.width, d.height);
      ms.push_back(elapsed_ms(start));
      progress.step("shade", "run " + std::to_string(i + 1) + "/" + std::to_string(o.repeats));
    }
    r.preparation.push_back({"shade", true, summarize(ms).median_ms,
                             "median of " + std::to_string(o.repeats) + " runs"});
    r.skipped.push_back(
        {"shading quality settings",
         "this build's renderer has no setting that trades time for error, so no shading rows "
         "are measured against a converged reference"});
  } else {
    const auto start = Clock::now();
    const Frame<float> image = load_linear_image(in.image_path, in.linear_image, true);
    linear = fit_to_display(image, d.width, d.height);
    r.preparation.push_back({"load", true, elapsed_ms(start),
                             image.width() == d.width && image.height() == d.height
                                 ? "decoded to linear light"
                                 : "decoded and box-filtered to the display size in linear light"});
    r.skipped.push_back({"shading", "input is an image"});
    progress.step("load");
  }
  r.width = linear.width();
  r.height = linear.height();
  r.input_stats = quantize::check_input(linear, d.levels);

  const auto& defs = quantizer_metrics();
  r.primary_figure = o.primary.empty() ? defs.front().name : o.primary;
  auto primary = std::find_if(defs.begin(), defs.end(),
                              [&](const MetricDef& m) { return m.name == r.primary_figure; });
  if (primary == defs.end()) {
    std::string known;
    for (const auto& m : defs) known += (known.empty() ? "" : ", ") + m.name;
    throw Error(ErrorCode::kNotFound,
                "--primary " + r.primary_figure + ": no such error figure; known: " + known);
  }
  r.primary_higher_is_better = primary->higher_is_better;

  const double megapixels = static_cast<double>(linear.pixel_count()) / 1e6;
  for (const Variant& v : variants) {
    const quantize::Method& method = quantize::find_method(v.method);
    quantize::Options qo;
    qo.seed = o.seed;
    qo.threads = o.threads;
    for (const Setting& s : v.settings) {
      for (const Knob& k : quality_knobs()) {
        if (k.stage == v.stage && k.method == v.method && k.name == s.name) k.apply(qo, s.value);
      }
    }
    Row row;
    row.variant = v;
    row.levels = d.level_count();
    row.threads = o.threads;
    // Resolution-expanding cells (Method::expand = n) take the scene at 1/n of the size
    // and are compared with it replicated back up, cropped to the display.
    const int n = method.expand;
    Frame<float> coarse;
    if (n > 1) coarse = fit_to_display(linear, (linear.width() + n - 1) / n, (linear.height() + n - 1) / n);
    const Frame<float>& input = n > 1 ? coarse : linear;
    std::vector<double> ms;
    LevelFrame first;
    bool identical = true;
    for (int i = 0; i < o.repeats; ++i) {
      const auto start = Clock::now();
      LevelFrame levels = method.run(input, d.levels, qo);
      if (n > 1) levels = quantize::crop(levels, linear.width(), linear.height());
      ms.push_back(elapsed_ms(start));
      if (i == 0) first = std::move(levels);
      else identical = identical && levels == first;
      progress.step(v.label(), "run " + std::to_string(i + 1) + "/" + std::to_string(o.repeats));
    }
    if (first.width() != linear.width() || first.height() != linear.height()) {
      throw Error(ErrorCode::kInternal, "method " + v.method + " returned a " +
                                            std::to_string(first.width()) + "x" +
                                            std::to_string(first.height()) + " frame for a " +
                                            std::to_string(linear.width()) + "x" +
                                            std::to_string(linear.height()) + " input");
    }
    for (uint8_t k : first.samples()) {
      if (k >= d.level_count()) {
        throw Error(ErrorCode::kInternal, "method " + v.method + " produced level " +
                                              std::to_string(k) + " on a display of " +
                                              std::to_string(d.level_count()) + " levels");
      }
    }
    row.timing = summarize(ms);
    row.megapixels_per_second =
        row.timing.median_ms > 0 ? megapixels / (row.timing.median_ms / 1e3) : 0.0;
    const Frame<float> displayed = metrics::displayed_intensity(first, d.levels);
    const Frame<float> reference =
        n > 1 ? quantize::crop(quantize::expand_nearest(coarse, n), linear.width(), linear.height()) : linear;
    for (const MetricDef& m : defs) row.figures.push_back(m.compute(reference, displayed, d.levels));
    row.note = o.repeats > 1 ? (identical ? "output identical across runs"
                                          : "output differs between runs with the same seed")
                             : "";
    r.rows.push_back(std::move(row));
  }
  progress.finish();
  mark_pareto(r.rows, r.primary_figure, r.primary_higher_is_better);
  return r;
}

}  // namespace phosphor::cli::report
