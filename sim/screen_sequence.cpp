#include "sim/screen_sequence.h"

#include <cstdio>
#include <filesystem>

#include "io/image_io.h"

namespace phosphor::sim {

ScreenSequence::ScreenSequence(DisplaySpec spec, ScreenOptions options, bool physics)
    : model_(spec),
      options_(std::move(options)),
      physics_(physics),
      persistence_(physics ? spec.physics.persistence_ms : 0.0, 1000.0 / spec.physics.refresh_hz) {
  if (options_.theme.empty()) options_.theme = spec.theme;
  if (physics_ && spec.physics.spot_sigma > 0.0) options_.spot_sigma = spec.physics.spot_sigma;
  check_theme(options_.theme);
}

Frame<uint8_t> ScreenSequence::show(const std::vector<uint8_t>& framebuffer) {
  model_.load_framebuffer(framebuffer);
  const DisplaySpec& d = model_.spec();
  light_ = model_.relative_light(Plane::kCurrent);  // r, g, b on a colour display
  if (physics_ && d.layout.order == MemoryOrder::kTwoPlane && d.physics.ghosting > 0.0) {
    // The panel first shows what the controller's previous plane holds; from then on it
    // remembers what it showed, ghosts included.
    if (!epaper_) epaper_.emplace(model_.relative_luminance(Plane::kPrevious), d.physics.ghosting);
    light_ = epaper_->refresh(light_);
  }
  if (physics_ && d.physics.persistence_ms > 0.0) light_ = persistence_.advance(light_);
  ++frames_;
  return render_screen(light_, options_);
}

std::string numbered_frame_path(const std::string& dir, const std::string& prefix, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%04d.png", prefix.c_str(), index);
  return (std::filesystem::path(dir) / name).string();
}

std::string ScreenSequence::show_and_write(const std::vector<uint8_t>& framebuffer, const std::string& dir,
                                           const std::string& prefix) {
  const Frame<uint8_t> picture = show(framebuffer);
  const std::string path = numbered_frame_path(dir, prefix, frames_);
  write_png(path, picture);
  return path;
}

}  // namespace phosphor::sim
