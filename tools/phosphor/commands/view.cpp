// view: the emulated screen in a live window (SDL2). Frames are the given images in turn
// (or the built-in scene), drawn through the display's physics under --physics, at the
// display's refresh rate; Esc, q or closing the window ends it.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "driver/encode.h"
#include "driver/error.h"
#include "host/shade/scene.h"
#include "host/shade/renderer.h"
#include "io/image_io.h"
#include "sim/screen_sequence.h"
#include "tools/phosphor/command.h"
#if PHOSPHOR_HAVE_SDL2
#include <chrono>
#include <thread>

#include "sim/window/screen_window.h"
#endif

namespace phosphor::cli {
namespace {

struct ViewFlags {
  std::vector<std::string> images;
  bool linear = false;
  int frames = 0;
  double fps = 0;
  std::string screenshot;
};

#if PHOSPHOR_HAVE_SDL2
void run_view(const CommonFlags& flags, const ViewFlags& v) {
  const PipelineOptions o = pipeline_options(flags);
  const DisplaySpec& d = o.display;
  validate(d);
  const quantize::Method& method = quantize::find_method(o.method);
  const int n = method.expand;
  const int scene_w = (d.width + n - 1) / n, scene_h = (d.height + n - 1) / n;
  // Quantize every frame once, up front: the window then only encodes and draws.
  std::vector<LevelFrame> frames;
  std::vector<Frame<float>> sources;
  if (v.images.empty()) {
    shade::RenderOptions render;
    render.colour = d.is_colour();
    sources.push_back(shade::render(shade::default_scene(), scene_w, scene_h, render, nullptr));
  } else {
    for (const auto& path : v.images) {
      sources.push_back(fit_to_display(load_for_display(path, v.linear, d), scene_w, scene_h));
    }
  }
  for (const auto& s : sources) {
    LevelFrame levels = quantize_for_display(method, s, d, o.quantize);
    if (n > 1) levels = quantize::crop(levels, d.width, d.height);
    frames.push_back(std::move(levels));
  }
  sim::ScreenSequence sequence(d, o.screen, o.physics);
  const double fps = v.fps > 0 ? v.fps : std::min(60.0, d.physics.refresh_hz);
  std::unique_ptr<sim::ScreenWindow> window;
  std::printf("phosphor view: %s, %zu frame(s) at %.3g Hz; press Esc or q to close\n", d.name.c_str(),
              frames.size(), fps);
  const bool two_plane = d.layout.order == MemoryOrder::kTwoPlane;
  for (int i = 0; v.frames == 0 || i < v.frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const LevelFrame& cur = frames[i % frames.size()];
    const LevelFrame& prev = frames[(i + frames.size() - 1) % frames.size()];
    const Frame<uint8_t> picture = sequence.show(two_plane && i > 0 ? encode(d, cur, prev) : encode(d, cur));
    if (!window) window = std::make_unique<sim::ScreenWindow>("phosphor: " + d.name, picture.width(), picture.height());
    window->present(picture);
    if (window->quit_requested()) break;
    const auto next = start + std::chrono::duration<double>(1.0 / fps);
    if (v.frames == 0 || i + 1 < v.frames) std::this_thread::sleep_until(next);
  }
  if (!v.screenshot.empty() && window) {
    write_png(v.screenshot, window->read_back());
    std::printf("wrote %s\n", v.screenshot.c_str());
  }
}
#else
void run_view(const CommonFlags&, const ViewFlags&) {
  throw Error(ErrorCode::kUnsupported,
              "this phosphor was built without SDL2, so it has no live window; install libsdl2-dev "
              "(scripts/packages/display.txt), rebuild, or use 'phosphor play' for numbered PNGs");
}
#endif

PHOSPHOR_COMMAND(36, [](CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<CommonFlags>();
  auto v = std::make_shared<ViewFlags>();
  auto* cmd = app.add_subcommand("view", "show the emulated screen in a live window (SDL2)");
  cmd->add_option("images", v->images, "images shown as consecutive frames, looping (default: the built-in scene)");
  cmd->add_flag("--linear", v->linear, "PNG/PGM codes are linear intensity, not sRGB");
  cmd->add_option("--frames", v->frames, "stop after this many frames (0: until the window is closed)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--fps", v->fps, "frames per second (default: the display's refresh rate, at most 60)")
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--screenshot", v->screenshot, "write what the window shows at the end to this PNG");
  add_common_flags(cmd, *flags);
  cmd->callback([flags, v, &exit_code] {
    run_view(*flags, *v);
    exit_code = 0;
  });
});

}  // namespace
}  // namespace phosphor::cli
