#include "tools/phosphor/command.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "driver/error.h"
#include "driver/limits.h"
#include "driver/presets.h"
#include "io/display_spec_json.h"

namespace phosphor::cli {

namespace {
std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> commands;
  return commands;
}
}  // namespace

CommandRegistrar::CommandRegistrar(int order, CommandSetup setup) {
  registry().emplace_back(order, std::move(setup));
}

void setup_commands(CLI::App& app, int& exit_code) {
  auto& commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : commands) setup(app, exit_code);
}

void add_common_flags(CLI::App* cmd, CommonFlags& f) {
  if (f.display.empty()) f.display = kDefaultDisplay;
  cmd->add_option("--display,-d", f.display, "display preset (see 'phosphor list displays') or a display spec .json file (docs/display-model.md)")
      ->capture_default_str();
  cmd->add_option("--method,-m", f.method, "quantizer method (see 'phosphor list methods')")
      ->capture_default_str();
  cmd->add_option("--out,-o", f.out, "output folder")->capture_default_str();
  cmd->add_option("--seed", f.seed, "seed for methods with random choices")->capture_default_str();
  cmd->add_option("--threads", f.threads, "threads for methods that use them (output is the same for any count)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--dbs-rounds", f.dbs_rounds,
                  "--method dbs: rounds of perturb-and-re-descend after the search converges; each lowers the "
                  "error and costs about a third of the search without rounds (docs/quantize.md)")
      ->check(CLI::Range(0, quantize::kMaxDbsRounds))
      ->each([&f](const std::string&) { f.dbs_rounds_given = true; })
      ->capture_default_str();
  cmd->add_option("--scale", f.scale, "screen.png pixels per device pixel")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  cmd->add_option("--gap", f.gap, "dark pixels between device pixels in screen.png")
      ->check(CLI::Range(0, 15))
      ->capture_default_str();
  cmd->add_option("--theme", f.theme, "screen colour: white, green, amber, lcd, epaper (default: the display's)");
  cmd->add_flag("--physics", f.physics,
                "draw screen.png through the display's physical model: Gaussian beam spot (use --scale 4 "
                "or more to see it), e-paper ghosting");
}

PipelineOptions pipeline_options(const CommonFlags& f) {
  // Another method would ignore the rounds: say so rather than run something else than asked.
  if (f.dbs_rounds_given && f.method != "dbs") {
    throw Error(ErrorCode::kInvalidInput, "--dbs-rounds " + std::to_string(f.dbs_rounds) + ": only --method dbs has " +
                                              "perturbation rounds, and the method is '" + f.method +
                                              "'; drop --dbs-rounds or use --method dbs");
  }
  PipelineOptions o;
  o.display = resolve_display(f.display);
  o.method = f.method;
  o.quantize.seed = f.seed;
  o.quantize.threads = f.threads;
  o.quantize.dbs_rounds = f.dbs_rounds;
  o.out_dir = f.out;
  o.screen.scale = f.scale;
  o.screen.gap = f.gap;
  o.screen.theme = f.theme;
  o.physics = f.physics;
  return o;
}

void apply_size_flag(const std::string& size, DisplaySpec& display) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') || w < 1 ||
      h < 1 || w > kMaxFrameWidth || h > kMaxFrameHeight) {
    throw Error(ErrorCode::kInvalidInput, "--size " + size + ": expected WxH with 1 <= W <= " +
                                              std::to_string(kMaxFrameWidth) + " and 1 <= H <= " +
                                              std::to_string(kMaxFrameHeight) + ", e.g. --size 512x512");
  }
  display.width = w;
  display.height = h;
  display.layout.pitch_bytes = 0;  // the preset's pitch was for its own width
  validate(display);
}

void print_stages(const PipelineResult& r) {
  std::printf("%-22s %10s  %s\n", "stage", "ms", "note");
  double total = 0;
  for (const auto& s : r.stages) {
    if (s.ran) {
      std::printf("%-22s %10.2f  %s\n", s.name.c_str(), s.milliseconds, s.note.c_str());
      if (s.name.find('.') == std::string::npos) total += s.milliseconds;  // "shade.raster" is inside "shade"
    } else {
      std::printf("%-22s %10s  %s\n", s.name.c_str(), "skipped", s.note.c_str());
    }
  }
  std::printf("%-22s %10.2f\n", "total", total);
  for (const auto& f : r.figures) {
    std::printf("%s = %.6g  [%s]\n", f.name.c_str(), f.value, f.viewing_condition.c_str());
  }
  if (r.input_stats.above_max || r.input_stats.below_min) {
    std::printf("note: %zu pixels above the brightest level and %zu below the darkest were saturated\n",
                r.input_stats.above_max, r.input_stats.below_min);
  }
  for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
}

}  // namespace phosphor::cli
