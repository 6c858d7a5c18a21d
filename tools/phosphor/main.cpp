// phosphor: the command line. Each subcommand parses its flags, runs, and turns any
// phosphor::Error into one stderr line and a non-zero exit.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "driver/error.h"
#include "driver/presets.h"
#include "host/quantize/quantizer.h"
#include "host/shade/scene_json.h"
#include "tools/phosphor/pipeline.h"

namespace {

using namespace phosphor;

void print_stages(const cli::PipelineResult& r) {
  std::printf("%-10s %10s  %s\n", "stage", "ms", "note");
  double total = 0;
  for (const auto& s : r.stages) {
    if (s.ran) {
      std::printf("%-10s %10.2f  %s\n", s.name.c_str(), s.milliseconds, s.note.c_str());
      total += s.milliseconds;
    } else {
      std::printf("%-10s %10s  %s\n", s.name.c_str(), "skipped", s.note.c_str());
    }
  }
  std::printf("%-10s %10.2f\n", "total", total);
  for (const auto& f : r.figures) {
    std::printf("%s = %.6g  [%s]\n", f.name.c_str(), f.value, f.viewing_condition.c_str());
  }
  if (r.input_stats.above_max || r.input_stats.below_min) {
    std::printf("note: %zu pixels above the brightest level and %zu below the darkest were saturated\n",
                r.input_stats.above_max, r.input_stats.below_min);
  }
  for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
}

struct CommonFlags {
  std::string display = kDefaultDisplay;
  std::string method = "ordered2";
  std::string out = "out";
  uint64_t seed = 1;
  int scale = 1;
  int gap = 0;
  std::string theme;
};

void add_common(CLI::App* cmd, CommonFlags& f) {
  cmd->add_option("--display,-d", f.display, "display preset (see 'phosphor list displays')")
      ->capture_default_str();
  cmd->add_option("--method,-m", f.method, "quantizer method (see 'phosphor list methods')")
      ->capture_default_str();
  cmd->add_option("--out,-o", f.out, "output folder")->capture_default_str();
  cmd->add_option("--seed", f.seed, "seed for methods with random choices")->capture_default_str();
  cmd->add_option("--scale", f.scale, "screen.png pixels per device pixel")
      ->check(CLI::Range(1, 16))->capture_default_str();
  cmd->add_option("--gap", f.gap, "dark pixels between device pixels in screen.png")
      ->check(CLI::Range(0, 15))->capture_default_str();
  cmd->add_option("--theme", f.theme, "screen colour: white, green, amber (default: the display's)");
}

cli::PipelineOptions pipeline_options(const CommonFlags& f) {
  cli::PipelineOptions o;
  o.display = find_display_preset(f.display);
  o.method = f.method;
  o.quantize.seed = f.seed;
  o.out_dir = f.out;
  o.screen.scale = f.scale;
  o.screen.gap = f.gap;
  o.screen.theme = f.theme;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"phosphor: display-device simulator and framebuffer driver for limited-intensity raster displays"};
  app.require_subcommand(1);

  CommonFlags demo_flags;
  auto* demo = app.add_subcommand("demo", "render the built-in scene on the default bilevel monitor");
  add_common(demo, demo_flags);

  CommonFlags render_flags;
  std::string scene_path;
  auto* render = app.add_subcommand("render", "shade a scene, quantize, encode and show it");
  render->add_option("scene", scene_path, "scene JSON file")->required();
  add_common(render, render_flags);

  CommonFlags quant_flags;
  std::string image_path;
  bool linear_input = false;
  auto* quant = app.add_subcommand("quantize", "quantize an image for a display");
  quant->add_option("image", image_path, "PNG, PGM/PPM or PFM image")->required();
  quant->add_flag("--linear", linear_input, "PNG/PGM codes are linear intensity, not sRGB");
  add_common(quant, quant_flags);

  auto* list = app.add_subcommand("list", "list displays or methods");
  list->require_subcommand(1);
  auto* list_displays = list->add_subcommand("displays", "display presets and their parameters");
  auto* list_methods = list->add_subcommand("methods", "quantizer methods");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    if (*demo || *render || *quant) {
      cli::PipelineInput input;
      const CommonFlags& flags = *demo ? demo_flags : *render ? render_flags : quant_flags;
      if (*demo) {
        input.scene = shade::default_scene();
        input.source_name = "built-in default scene";
      } else if (*render) {
        input.scene = shade::load_scene(scene_path);
        input.source_name = scene_path;
      } else {
        input.image_path = image_path;
        input.linear_image = linear_input;
        input.source_name = image_path;
      }
      const auto result = cli::run_pipeline(input, pipeline_options(flags));
      print_stages(result);
      return 0;
    }
    if (*list_displays) {
      for (const auto& d : display_presets()) {
        std::printf("%-18s %4dx%-4d %3d levels  %-11s %-12s %d bpp  %s\n", d.name.c_str(), d.width,
                    d.height, d.level_count(), to_string(d.levels.spacing()).c_str(),
                    to_string(d.storage).c_str(), d.layout.bits_per_pixel, d.description.c_str());
      }
      return 0;
    }
    if (*list_methods) {
      for (const auto& m : quantize::methods()) {
        std::printf("%-14s %s\n", m.name.c_str(), m.description.c_str());
      }
      return 0;
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "phosphor: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phosphor: internal error: %s\n", e.what());
    return 70;
  }
  return 0;
}
