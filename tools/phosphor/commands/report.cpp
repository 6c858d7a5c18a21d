// report: every applicable method (and every time-for-error setting) on one input, each run
// several times; writes report.csv, report.json and report.svg.
#include <cmath>
#include <cstdio>
#include <memory>

#include "driver/presets.h"
#include "io/display_spec_json.h"
#include "host/shade/scene.h"
#include "host/shade/scene_json.h"
#include "tools/phosphor/command.h"
#include "tools/phosphor/report_files.h"
#include "tools/phosphor/report_runner.h"
#include "tools/phosphor/run_files.h"

namespace phosphor::cli {
namespace {

struct ReportFlags {
  std::string input;
  std::string display = kDefaultDisplay;
  std::string out = "out";
  std::vector<std::string> methods;
  std::string primary;
  int repeats = 5;
  int threads = 1;
  uint64_t seed = 1;
  bool linear = false;
  bool quiet = false;
};

bool is_scene_file(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

PHOSPHOR_COMMAND(40, [](CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ReportFlags>();
  auto* cmd = app.add_subcommand(
      "report", "error against run time: every applicable method, each run several times");
  cmd->add_option("input", f->input,
                  "scene JSON (.json) or image (PNG, PGM/PPM, PFM); default: the built-in demo scene");
  cmd->add_option("--display,-d", f->display, "display preset (see 'phosphor list displays') or a display spec .json file")
      ->capture_default_str();
  cmd->add_option("--out,-o", f->out, "output folder for report.csv, report.json, report.svg")
      ->capture_default_str();
  cmd->add_option("--method,-m", f->methods, "measure only these methods (repeatable)");
  cmd->add_option("--repeats,-r", f->repeats, "runs per point; the median is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--threads,-j", f->threads, "threads each method may use")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "seed for methods with random choices")->capture_default_str();
  cmd->add_option("--primary", f->primary, "error figure the SVG plots (default: the first, gaussian_psnr_db)");
  cmd->add_flag("--linear", f->linear, "PNG/PGM codes are linear intensity, not sRGB");
  cmd->add_flag("--quiet,-q", f->quiet, "no progress bar on stderr");
  cmd->callback([f, &exit_code] {
    report::ReportOptions o;
    o.display = resolve_display(f->display);
    o.repeats = f->repeats;
    o.threads = f->threads;
    o.seed = f->seed;
    o.only_methods = f->methods;
    o.primary = f->primary;
    o.progress = !f->quiet;
    prepare_out_dir(f->out);  // a bad --out fails before any work
    PipelineInput input;
    if (f->input.empty()) {
      input.scene = shade::default_scene();
      input.source_name = "built-in demo scene";
    } else if (is_scene_file(f->input)) {
      input.scene = shade::load_scene(f->input);
      input.source_name = f->input;
    } else {
      input.image_path = f->input;
      input.linear_image = f->linear;
      input.source_name = f->input;
    }
    const report::ReportResult r = report::run_report(input, o);
    std::printf("%-28s %-16s %10s %10s %10s %9s  %s\n", "method", "figure", "value", "median ms", "spread ms",
                "Mpx/s", "front");
    for (const auto& row : r.rows) {
      // Quantizer rows show the primary figure, shading rows their error against the reference.
      const std::string figure = row.variant.stage == "shade" ? report::kShadeFigure : r.primary_figure;
      double v = std::nan("");
      for (const auto& fig : row.figures) {
        if (fig.name == figure) v = fig.value;
      }
      std::printf("%-28s %-16s %10.4f %10.3f %10.3f %9.2f  %s\n", row.variant.label().c_str(), figure.c_str(), v,
                  row.timing.median_ms, row.timing.max_ms - row.timing.min_ms, row.megapixels_per_second,
                  row.pareto ? "yes" : "");
    }
    for (const auto& s : r.skipped) std::printf("skipped: %s (%s)\n", s.what.c_str(), s.why.c_str());
    for (const auto& path : report::write_report_files(r, f->out)) std::printf("wrote %s\n", path.c_str());
    exit_code = 0;
  });
});

}  // namespace
}  // namespace phosphor::cli
