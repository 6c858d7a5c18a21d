#include "tools/phosphor/pipeline.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "driver/encode.h"
#include "driver/error.h"
#include "io/image_io.h"
#include "host/shade/renderer.h"
#include "sim/display_model.h"
#include "sim/screen_sequence.h"
#include "tools/phosphor/display_figures.h"
#include "tools/phosphor/run_files.h"

namespace phosphor::cli {

namespace fs = std::filesystem;

namespace {

class StageTimer {
 public:
  StageTimer(std::vector<StageRecord>& log, std::string name)
      : log_(log), name_(std::move(name)), start_(std::chrono::steady_clock::now()) {}
  void done(std::string note = {}) {
    const auto end = std::chrono::steady_clock::now();
    log_.push_back({name_, true, std::chrono::duration<double, std::milli>(end - start_).count(),
                    std::move(note)});
  }

 private:
  std::vector<StageRecord>& log_;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

void skipped(std::vector<StageRecord>& log, std::string name, std::string why) {
  log.push_back({std::move(name), false, 0.0, std::move(why)});
}

void write_report(const std::string& path, const PipelineInput& in, const PipelineOptions& o,
                  const PipelineResult& r) {
  nlohmann::json j;
  j["display"] = display_json(o.display);
  j["method"] = o.method;
  j["seed"] = o.quantize.seed;
  j["source"] = in.source_name;
  j["input"] = input_stats_json(r.input_stats);
  for (const auto& s : r.stages) {
    j["stages"].push_back({{"name", s.name},
                           {"status", s.ran ? "run" : "skipped"},
                           {"milliseconds", s.milliseconds},
                           {"note", s.note}});
  }
  j["errors"] = nlohmann::json::array();
  for (const auto& f : r.figures) j["errors"].push_back(figure_json(f));
  write_text_file(path, j.dump(2) + "\n");
}

// A grey image shown on a colour display: the same light in r, g and b.
Frame<float> grey_to_rgb(const Frame<float>& grey) {
  Frame<float> rgb(grey.width(), grey.height(), 3);
  for (size_t i = 0; i < grey.samples().size(); ++i) {
    for (int c = 0; c < 3; ++c) rgb.samples()[i * 3 + c] = grey.samples()[i];
  }
  return rgb;
}

// What the shading used and what it left out. `colour` (unequal r, g, b in the scene) is
// a shading feature; colour output of a grey scene is not skipped colour but r = g = b.
std::string features_note(uint32_t features, bool colour_output) {
  uint32_t unused = shade::kAllFeatures & ~features;
  const bool grey_in_colour = colour_output && !(features & shade::kColour);
  if (grey_in_colour) unused &= ~shade::kColour;
  std::string used, skipped_names;
  for (const auto& f : shade::feature_names(features)) used += " " + f;
  for (const auto& f : shade::feature_names(unused)) skipped_names += " " + f;
  return "features:" + (used.empty() ? std::string(" none") : used) + "; skipped:" + skipped_names +
         (grey_in_colour ? "; colour output: the scene is grey, so r = g = b" : "");
}

}  // namespace

Frame<float> load_for_display(const std::string& path, bool linear_input, const DisplaySpec& display) {
  const Frame<float> image = load_linear_image(path, linear_input, !display.is_colour());
  return display.is_colour() && image.channels() == 1 ? grey_to_rgb(image) : image;
}

LevelFrame quantize_for_display(const quantize::Method& method, const Frame<float>& linear,
                                const DisplaySpec& display, const quantize::Options& options,
                                quantize::InputStats* stats) {
  if (display.is_colour()) {
    // One component per colour: each channel against its own component's levels.
    std::vector<LevelTable> tables;
    for (const ColourComponent& c : display.components) tables.push_back(c.levels);
    return quantize::quantize_channels(method, linear, tables, options, stats);
  }
  const quantize::InputStats s = check_input_for_display(linear, display);
  if (stats) *stats = s;
  return method.run(linear, display.levels, options);
}

quantize::InputStats check_input_for_display(const Frame<float>& linear, const DisplaySpec& display) {
  if (linear.channels() != display.channels()) {
    throw Error(ErrorCode::kInvalidInput, "a frame of " + std::to_string(linear.channels()) + " channels for " +
                                              display.name + ", which shows " + std::to_string(display.channels()));
  }
  if (!display.is_colour()) return quantize::check_input(linear, display.levels);
  quantize::InputStats sum;
  for (int c = 0; c < display.channels(); ++c) {
    const quantize::InputStats s = quantize::check_input(channel_plane(linear, c), display.components[c].levels);
    sum.below_min += s.below_min;
    sum.above_max += s.above_max;
  }
  return sum;
}

Frame<float> fit_to_display(const Frame<float>& image, int width, int height) {
  if (image.width() == width && image.height() == height) return image;
  // Box filter over each output pixel's footprint in linear light: keeps the mean tone.
  Frame<float> out(width, height, image.channels());
  const double sx = static_cast<double>(image.width()) / width;
  const double sy = static_cast<double>(image.height()) / height;
  for (int y = 0; y < height; ++y) {
    const int y0 = static_cast<int>(std::floor(y * sy));
    const int y1 = std::max(y0 + 1, static_cast<int>(std::floor((y + 1) * sy)));
    for (int x = 0; x < width; ++x) {
      const int x0 = static_cast<int>(std::floor(x * sx));
      const int x1 = std::max(x0 + 1, static_cast<int>(std::floor((x + 1) * sx)));
      for (int c = 0; c < image.channels(); ++c) {
        double acc = 0;
        for (int v = y0; v < y1; ++v) {
          for (int u = x0; u < x1; ++u) acc += image.at(u, v, c);
        }
        out.at(x, y, c) = static_cast<float>(acc / ((y1 - y0) * (x1 - x0)));
      }
    }
  }
  return out;
}

PipelineResult run_pipeline(const PipelineInput& in, const PipelineOptions& o) {
  validate(o.display);
  sim::check_theme(o.screen.theme.empty() ? o.display.theme : o.screen.theme);
  const quantize::Method& method = quantize::find_method(o.method);
  prepare_out_dir(o.out_dir);
  const DisplaySpec& d = o.display;
  PipelineResult r;

  // Resolution-expanding cells turn each scene pixel into n×n device pixels, so the scene
  // is made at 1/n of the display's size and the result cropped to it.
  const int n = method.expand;
  const int scene_w = (d.width + n - 1) / n, scene_h = (d.height + n - 1) / n;
  Frame<float> linear;
  if (in.scene) {
    StageTimer t(r.stages, "shade");
    shade::RenderStats stats;
    shade::RenderOptions render;
    render.colour = d.is_colour();  // a colour display keeps r, g, b; otherwise luminance
    linear = shade::render(*in.scene, scene_w, scene_h, render, &stats);
    t.done(features_note(stats.features, render.colour));
    // The renderer's own steps, each run or skipped with its reason.
    for (const auto& s : stats.stages) r.stages.push_back({"shade." + s.name, s.ran, s.milliseconds, s.note});
    skipped(r.stages, "load", "input is a scene");
  } else {
    skipped(r.stages, "shade", "input is an image");
    StageTimer t(r.stages, "load");
    const Frame<float> image = load_for_display(in.image_path, in.linear_image, d);
    linear = fit_to_display(image, scene_w, scene_h);
    t.done(image.width() == scene_w && image.height() == scene_h
               ? "decoded to linear light"
               : "decoded and fitted (box filter in linear light) from " + std::to_string(image.width()) + "x" +
                     std::to_string(image.height()) + " to " + std::to_string(scene_w) + "x" +
                     std::to_string(scene_h) + "; use --size WxH to quantize at the image's own size");
  }

  LevelFrame levels;
  {
    StageTimer t(r.stages, "quantize");
    levels = quantize_for_display(method, linear, d, o.quantize, &r.input_stats);
    if (n > 1) {
      levels = quantize::crop(levels, d.width, d.height);
      linear = quantize::crop(quantize::expand_nearest(linear, n), d.width, d.height);
    }
    t.done(o.method + (n > 1 ? " (" + std::to_string(n) + "x" + std::to_string(n) + " device pixels per scene pixel)" : "") +
           (d.is_colour() ? "; r, g, b each against its own level table" : ""));
  }
  std::vector<uint8_t> framebuffer;
  {
    StageTimer t(r.stages, "encode");
    framebuffer = encode(d, levels);
    t.done(std::to_string(framebuffer.size()) + " bytes, " + to_string(d.storage) + ", " +
           std::to_string(d.layout.bits_per_pixel) + " bpp");
  }
  Frame<float> light;  // luminance, or r, g, b on a colour display
  {
    StageTimer t(r.stages, "display");
    sim::DisplayModel model(d);
    model.load_framebuffer(framebuffer);
    light = model.relative_light();
    t.done("simulated " + d.name);
  }
  {
    StageTimer t(r.stages, "metrics");
    r.figures = DisplayFigures(linear, d).figures(light);
    t.done(d.is_colour() ? "HVS-PSNR, Gaussian PSNR, tone bias, SSIM(HVS) per colour component r, g, b; linear light"
                         : "HVS-PSNR, Gaussian PSNR, tone bias, SSIM(HVS); linear light");
  }
  {
    StageTimer t(r.stages, "write");
    const fs::path dir(o.out_dir);
    auto file = [&](const char* name) {
      r.files.push_back((dir / name).string());
      return r.files.back();
    };
    if (in.scene) write_pfm(file("intensity.pfm"), linear);
    if (d.is_colour()) {
      write_pnm(file("levels.ppm"), levels, d.level_count() - 1);  // k of r, g, b per pixel
    } else {
      write_pgm(file("levels.pgm"), levels, d.level_count() - 1);
    }
    {
      const std::string p = file("framebuffer.bin");
      std::ofstream fb(p, std::ios::binary);
      fb.write(reinterpret_cast<const char*>(framebuffer.data()),
               static_cast<std::streamsize>(framebuffer.size()));
      if (!fb) throw Error(ErrorCode::kIo, p + ": write failed");
    }
    sim::ScreenOptions screen = o.screen;
    if (screen.theme.empty()) screen.theme = d.theme;
    if (!o.physics) write_png(file("screen.png"), sim::render_screen(light, screen));
    t.done();
  }
  if (o.physics) {
    StageTimer t(r.stages, "physics");
    sim::ScreenOptions screen = o.screen;
    if (screen.theme.empty()) screen.theme = d.theme;
    sim::ScreenSequence sequence(d, screen, true);
    write_png((fs::path(o.out_dir) / "screen.png").string(), sequence.show(framebuffer));
    r.files.push_back((fs::path(o.out_dir) / "screen.png").string());
    std::string note;
    auto add = [&note](const std::string& s) { note += (note.empty() ? "" : "; ") + s; };
    if (d.physics.spot_sigma > 0) add("Gaussian spot sigma " + std::to_string(d.physics.spot_sigma) + " pitch");
    if (d.layout.order == MemoryOrder::kTwoPlane && d.physics.ghosting > 0) {
      add("e-paper ghost of the previous plane, g = " + std::to_string(d.physics.ghosting));
    }
    if (d.physics.persistence_ms > 0) add("persistence: a still picture shows its own intensity");
    t.done(note.empty() ? "display has no physical model parameters" : note);
  } else {
    skipped(r.stages, "physics", "off: --physics draws screen.png with the beam spot, persistence and ghosting");
  }
  write_report((fs::path(o.out_dir) / "report.json").string(), in, o, r);
  r.files.push_back((fs::path(o.out_dir) / "report.json").string());
  return r;
}

}  // namespace phosphor::cli
