// play: a sequence of images shown one after another on the emulated display, the
// display's physics (phosphor persistence, e-paper ghosting, beam spot) carried from
// frame to frame; writes screen-0001.png, screen-0002.png, ... and levels-NNNN.pgm.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "driver/encode.h"
#include "driver/error.h"
#include "io/image_io.h"
#include "sim/screen_sequence.h"
#include "tools/phosphor/command.h"

namespace phosphor::cli {
namespace {

constexpr size_t kMaxFrames = 10000;

PHOSPHOR_COMMAND(35, [](CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<CommonFlags>();
  auto images = std::make_shared<std::vector<std::string>>();
  auto linear = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "play", "show images as consecutive frames (numbered PNGs), with persistence and ghosting under --physics");
  cmd->add_option("images", *images, "PNG, PGM/PPM or PFM images, one per frame, in order")->required();
  cmd->add_flag("--linear", *linear, "PNG/PGM codes are linear intensity, not sRGB");
  add_common_flags(cmd, *flags);
  cmd->callback([flags, images, linear, &exit_code] {
    const PipelineOptions o = pipeline_options(*flags);
    const DisplaySpec& d = o.display;
    validate(d);
    if (images->size() > kMaxFrames) {
      throw Error(ErrorCode::kLimit, std::to_string(images->size()) + " frames; play takes at most " +
                                         std::to_string(kMaxFrames));
    }
    const quantize::Method& method = quantize::find_method(o.method);
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec || !std::filesystem::is_directory(o.out_dir)) {
      throw Error(ErrorCode::kIo, "--out " + o.out_dir + ": cannot create the output folder; choose a writable folder");
    }
    sim::ScreenSequence sequence(d, o.screen, o.physics);
    LevelFrame previous;
    for (size_t i = 0; i < images->size(); ++i) {
      const Frame<float> image = load_for_display((*images)[i], *linear, d);
      // Resolution-expanding cells make n×n device pixels of each image pixel (as in render).
      const int n = method.expand;
      const Frame<float> fitted = fit_to_display(image, (d.width + n - 1) / n, (d.height + n - 1) / n);
      LevelFrame levels = quantize_for_display(method, fitted, d, o.quantize);
      if (n > 1) levels = quantize::crop(levels, d.width, d.height);
      // An e-paper driver writes the image it sent last into the previous plane.
      const bool two_plane = d.layout.order == MemoryOrder::kTwoPlane;
      const std::vector<uint8_t> fb = two_plane && i > 0 ? encode(d, levels, previous) : encode(d, levels);
      const std::string png = sequence.show_and_write(fb, o.out_dir);
      char pgm[64];  // k per pixel; k of r, g, b (PPM) on a colour display
      std::snprintf(pgm, sizeof pgm, d.is_colour() ? "levels-%04zu.ppm" : "levels-%04zu.pgm", i + 1);
      write_pnm((std::filesystem::path(o.out_dir) / pgm).string(), levels, d.level_count() - 1);
      std::printf("frame %zu: %s -> %s\n", i + 1, (*images)[i].c_str(), png.c_str());
      previous = levels;
    }
    std::printf("%zu frames on %s%s\n", images->size(), d.name.c_str(),
                o.physics ? " with its physical model" : "");
    exit_code = 0;
  });
});

}  // namespace
}  // namespace phosphor::cli
