#include "tools/phosphor/report_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <memory>

#include "driver/error.h"
#include "host/shade/renderer.h"
#include "io/image_io.h"
#include "sim/display_model.h"
#include "tools/phosphor/display_figures.h"

namespace phosphor::cli::report {

namespace {

// Sets `value` on every light `wants` picks; returns how many it changed.
int set_on_lights(shade::Scene& scene, bool (*wants)(const shade::Light&), int shade::Light::*field,
                  const std::string& value) {
  int changed = 0;
  for (shade::Light& l : scene.lights) {
    if (!wants(l)) continue;
    l.*field = std::stoi(value);
    ++changed;
  }
  return changed;
}

}  // namespace

const std::vector<Knob>& quality_knobs() {
  static const std::vector<Knob> knobs = {
      {"quantize", "dbs_passes", {"1", "2", "4", "8"}, "", "",
       [](quantize::Options& o, const std::string& v) { o.dbs_passes = std::stoi(v); }, nullptr},
      // Sample points per distributed source: the penumbra and the source's own falloff
      // converge as they grow (the scene's shadows are computed per sample).
      {"shade", "light_samples", {"1", "4", "16", "64"}, "256", "distributed light (rectangle, disc or sphere)",
       nullptr,
       [](shade::Scene& s, const std::string& v) {
         return set_on_lights(s, [](const shade::Light& l) { return l.distributed(); }, &shade::Light::samples, v);
       }},
      // Shadow-map texels per side: the shadow edges converge as it grows.
      {"shade", "shadow_map_size", {"128", "256", "512", "1024"}, "2048", "light with \"shadow\": \"map\"",
       nullptr,
       [](shade::Scene& s, const std::string& v) {
         return set_on_lights(s, [](const shade::Light& l) { return l.shadow == shade::ShadowKind::kMap; },
                              &shade::Light::shadow_map_size, v);
       }},
  };
  return knobs;
}

std::string Variant::label() const {
  std::string s = method;
  for (const Setting& p : settings) s += " " + p.name + "=" + p.value;
  return s;
}

const std::vector<MetricDef>& quantizer_metrics() {
  static const std::vector<MetricDef> defs = {
      {"gaussian_psnr_db", true}, {"hvs_psnr_db", true}, {"ssim_hvs", true}, {"tone_bias", false}};
  return defs;
}

const std::vector<MetricDef>& shading_metrics() {
  static const std::vector<MetricDef> defs = {{kShadeFigure, true}, {"shade_rmse", false}};
  return defs;
}

namespace {

// shade_psnr_db and shade_rmse over every sample of the two frames.
std::vector<metrics::Figure> sample_figures(const Frame<float>& rendered, const Frame<float>& reference,
                                            const std::string& reference_setting) {
  double se = 0;
  for (size_t i = 0; i < rendered.samples().size(); ++i) {
    const double d = static_cast<double>(rendered.samples()[i]) - reference.samples()[i];
    se += d * d;
  }
  const double mse = rendered.samples().empty() ? 0.0 : se / static_cast<double>(rendered.samples().size());
  const std::string against = "intensity.pfm against the scene rendered with " + reference_setting +
                              " (others as in the scene), per pixel, linear light, unsaturated";
  return {{kShadeFigure, mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity(),
           "none: " + against + ", peak 1"},
          {"shade_rmse", std::sqrt(mse), "none: " + against}};
}

// Every figure of a point measured per channel: as it is on a monochrome display; on a
// colour display the worst component's figures, then each component's.
std::vector<metrics::Figure> row_figures(const std::vector<std::vector<metrics::Figure>>& per_channel,
                                         const std::vector<MetricDef>& defs, const DisplaySpec& display) {
  std::vector<metrics::Figure> out;
  if (!display.is_colour()) {
    for (const MetricDef& m : defs) {
      for (const metrics::Figure& f : per_channel.front()) {
        if (f.name == m.name) out.push_back(f);
      }
    }
    return out;
  }
  out = worst_component(per_channel, defs, display);
  for (metrics::Figure& f : component_figures(per_channel, display)) out.push_back(std::move(f));
  return out;
}

}  // namespace

std::vector<metrics::Figure> shading_figures(const Frame<float>& rendered, const Frame<float>& reference,
                                             const std::string& reference_setting, const DisplaySpec& display) {
  if (rendered.width() != reference.width() || rendered.height() != reference.height() ||
      rendered.channels() != reference.channels() || rendered.channels() != display.channels()) {
    throw Error(ErrorCode::kInternal, "shading figures: the render and its reference differ in size");
  }
  std::vector<std::vector<metrics::Figure>> per_channel;
  if (!display.is_colour()) {
    per_channel.push_back(sample_figures(rendered, reference, reference_setting));
  } else {
    for (int c = 0; c < display.channels(); ++c) {
      per_channel.push_back(sample_figures(channel_plane(rendered, c), channel_plane(reference, c), reference_setting));
    }
  }
  return row_figures(per_channel, shading_metrics(), display);
}

std::vector<metrics::Figure> worst_component(const std::vector<std::vector<metrics::Figure>>& per_channel,
                                             const std::vector<MetricDef>& defs, const DisplaySpec& display) {
  std::string names;
  for (const ColourComponent& c : display.components) names += (names.empty() ? "" : ", ") + c.name;
  std::vector<metrics::Figure> out;
  for (const MetricDef& m : defs) {
    // NaN is worse than any number, so a broken channel is not hidden by the others.
    auto worse = [&](const metrics::Figure& a, const metrics::Figure& b) {
      if (std::isnan(b.value)) return false;
      if (std::isnan(a.value)) return true;
      return m.higher_is_better ? a.value < b.value : std::abs(a.value) > std::abs(b.value);
    };
    const metrics::Figure* worst = nullptr;
    for (const std::vector<metrics::Figure>& channel : per_channel) {
      for (const metrics::Figure& f : channel) {
        if (f.name == m.name && (!worst || worse(f, *worst))) worst = &f;
      }
    }
    if (!worst) continue;
    out.push_back({m.name, worst->value,
                   worst->viewing_condition + "; the worst of the colour components " + names +
                       ", each alone, linear light relative to its own peak"});
  }
  return out;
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

std::vector<Variant> plan(const ReportOptions& o, std::vector<Skipped>& skipped, const shade::Scene* scene) {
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
      if (k.stage != "quantize" || m.knob.empty() || k.name != m.knob) continue;
      has_knob = true;
      for (const std::string& v : k.values) out.push_back({"quantize", m.name, {{k.name, v}}});
    }
    if (!has_knob) out.push_back({"quantize", m.name, {}});
  }
  if (!scene) return out;
  for (const Knob& k : quality_knobs()) {
    if (k.stage != "shade") continue;
    shade::Scene probe = *scene;
    if (!o.only_methods.empty()) {
      skipped.push_back({"shade " + k.name, "--method names quantizer methods; run without it to measure the "
                                            "shading settings"});
    } else if (k.apply_scene(probe, k.values.front()) == 0) {
      skipped.push_back({"shade " + k.name, "the scene has no " + k.applies_to});
    } else {
      for (const std::string& v : k.values) out.push_back({"shade", "render", {{k.name, v}}});
    }
  }
  return out;
}

void mark_pareto(std::vector<Row>& rows, const std::string& figure, bool higher_is_better) {
  auto value = [&](const Row& r, double& v) {
    for (const auto& f : r.figures) {
      if (f.name == figure && !std::isnan(f.value)) {
        // Larger is better from here on. A lower-is-better figure is an error's size: a
        // tone bias of -0.05 is as far off as +0.05, so it ranks by magnitude.
        v = higher_is_better ? f.value : -std::abs(f.value);
        return true;
      }
    }
    return false;
  };
  for (Row& r : rows) {
    double vr;
    if (!value(r, vr)) continue;
    r.pareto = true;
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
  const bool scene = in.scene.has_value();
  const std::vector<Variant> variants = plan(o, r.skipped, scene ? &*in.scene : nullptr);
  // One converged reference render per shading knob that has rows.
  std::vector<std::string> shade_knobs;
  for (const Variant& v : variants) {
    if (v.stage == "shade" && std::find(shade_knobs.begin(), shade_knobs.end(), v.settings[0].name) == shade_knobs.end()) {
      shade_knobs.push_back(v.settings[0].name);
    }
  }
  Progress progress(o.progress, (scene ? o.repeats : 1) + static_cast<int>(shade_knobs.size()) +
                                    static_cast<int>(variants.size()) * o.repeats);
  shade::RenderOptions render_options;
  render_options.threads = o.threads;
  render_options.colour = d.is_colour();  // r, g, b on a colour display, as `demo` renders it

  // The input every method sees: the shaded frame (timed over the same repeats) or the
  // decoded image fitted to the display.
  Frame<float> linear;
  if (scene) {
    // One Renderer drawing into one frame, as an animation would: the first run builds the
    // geometry and the view-independent shadow data, later runs reuse them and the frame.
    shade::Renderer renderer(*in.scene);
    std::vector<double> ms;
    for (int i = 0; i < o.repeats; ++i) {
      const auto start = Clock::now();
      renderer.render_into(linear, d.width, d.height, render_options, nullptr);
      ms.push_back(elapsed_ms(start));
      progress.step("shade", "run " + std::to_string(i + 1) + "/" + std::to_string(o.repeats));
    }
    r.preparation.push_back({"shade", true, summarize(ms).median_ms,
                             "median of " + std::to_string(o.repeats) + " frames of one renderer (the first builds the shadow data)"});
  } else {
    const auto start = Clock::now();
    const Frame<float> image = load_for_display(in.image_path, in.linear_image, d);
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
  r.input_stats = check_input_for_display(linear, d);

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
  auto finish_row = [&](Row& row, std::vector<double> ms, bool identical) {
    row.timing = summarize(std::move(ms));
    row.megapixels_per_second = row.timing.median_ms > 0 ? megapixels / (row.timing.median_ms / 1e3) : 0.0;
    row.threads = o.threads;
    row.note = o.repeats > 1 ? (identical ? "output identical across runs"
                                          : "output differs between runs with the same seed")
                             : "";
  };

  // What the figures compare against, built once per input (and once per expansion factor
  // of the resolution-expanding cells): the costly filtering of the original is shared.
  std::map<int, Frame<float>> coarse_inputs;
  std::map<int, std::unique_ptr<DisplayFigures>> figure_references;
  auto coarse_input = [&](int n) -> const Frame<float>& {
    auto it = coarse_inputs.find(n);
    if (it == coarse_inputs.end()) {
      it = coarse_inputs.emplace(n, fit_to_display(linear, (linear.width() + n - 1) / n,
                                                   (linear.height() + n - 1) / n)).first;
    }
    return it->second;
  };
  auto figure_reference = [&](int n) -> const DisplayFigures& {
    auto& ref = figure_references[n];
    if (!ref) {
      ref = std::make_unique<DisplayFigures>(
          n > 1 ? quantize::crop(quantize::expand_nearest(coarse_input(n), n), linear.width(), linear.height())
                : linear,
          d);
    }
    return *ref;
  };

  std::map<std::string, Frame<float>> shade_references;
  for (const Variant& v : variants) {
    Row row;
    row.variant = v;
    if (v.stage == "shade") {
      const Setting& setting = v.settings.front();
      const Knob& knob = *std::find_if(quality_knobs().begin(), quality_knobs().end(),
                                       [&](const Knob& k) { return k.stage == "shade" && k.name == setting.name; });
      const std::string reference_setting = knob.name + "=" + knob.reference;
      if (!shade_references.count(knob.name)) {
        shade::Scene converged = *in.scene;
        knob.apply_scene(converged, knob.reference);
        const auto start = Clock::now();
        shade_references[knob.name] = shade::render(converged, d.width, d.height, render_options, nullptr);
        r.preparation.push_back({"shade reference " + reference_setting, true, elapsed_ms(start),
                                 "the converged render the " + knob.name + " rows are measured against, once"});
        progress.step("shade reference " + reference_setting);
      }
      shade::Scene configured = *in.scene;
      knob.apply_scene(configured, setting.value);
      std::vector<double> ms;
      Frame<float> first;
      bool identical = true;
      for (int i = 0; i < o.repeats; ++i) {
        const auto start = Clock::now();
        Frame<float> rendered = shade::render(configured, d.width, d.height, render_options, nullptr);
        ms.push_back(elapsed_ms(start));
        if (i == 0) first = std::move(rendered);
        else identical = identical && rendered == first;
        progress.step(v.label(), "run " + std::to_string(i + 1) + "/" + std::to_string(o.repeats));
      }
      row.figures = shading_figures(first, shade_references[knob.name], reference_setting, d);
      finish_row(row, std::move(ms), identical);
      r.rows.push_back(std::move(row));
      continue;
    }

    const quantize::Method& method = quantize::find_method(v.method);
    quantize::Options qo;
    qo.seed = o.seed;
    qo.threads = o.threads;
    for (const Setting& s : v.settings) {
      for (const Knob& k : quality_knobs()) {
        if (k.stage == "quantize" && k.name == s.name) k.apply_quantize(qo, s.value);
      }
    }
    for (int c = 0; c < d.channels(); ++c) row.levels.push_back(d.channel_levels(c).levels());
    // Resolution-expanding cells (Method::expand = n) take the scene at 1/n of the size
    // and are compared with it replicated back up, cropped to the display.
    const int n = method.expand;
    const Frame<float>& input = n > 1 ? coarse_input(n) : linear;
    std::vector<double> ms;
    LevelFrame first;
    bool identical = true;
    for (int i = 0; i < o.repeats; ++i) {
      const auto start = Clock::now();
      // Monochrome: the method alone (the input was checked once above); colour: each
      // channel against its own component's levels, as `quantize` does it.
      LevelFrame levels = d.is_colour() ? quantize_for_display(method, input, d, qo) : method.run(input, d.levels, qo);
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
    for (size_t i = 0; i < first.samples().size(); ++i) {
      const int c = static_cast<int>(i % d.channels());
      const uint8_t k = first.samples()[i];
      if (k >= d.channel_levels(c).levels()) {
        throw Error(ErrorCode::kInternal, "method " + v.method + " produced level " + std::to_string(k) +
                                              (d.is_colour() ? " in component " + d.components[c].name : "") +
                                              " on a display of " + std::to_string(d.channel_levels(c).levels()) +
                                              " levels");
      }
    }
    finish_row(row, std::move(ms), identical);
    row.figures = row_figures(figure_reference(n).per_channel(sim::shown_light(d, first)), defs, d);
    r.rows.push_back(std::move(row));
  }
  progress.finish();
  mark_pareto(r.rows, r.primary_figure, r.primary_higher_is_better);
  // Each shading knob is measured against its own reference, so each has its own front.
  for (const std::string& knob : shade_knobs) {
    std::vector<Row> of_knob;
    for (const Row& row : r.rows) {
      if (row.variant.stage == "shade" && row.variant.settings.front().name == knob) of_knob.push_back(row);
    }
    mark_pareto(of_knob, kShadeFigure, true);
    size_t i = 0;
    for (Row& row : r.rows) {
      if (row.variant.stage == "shade" && row.variant.settings.front().name == knob) row.pareto = of_knob[i++].pareto;
    }
  }
  return r;
}

}  // namespace phosphor::cli::report
