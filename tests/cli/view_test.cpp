// `phosphor view` under a virtual X server (Xvfb): the live window shows exactly the
// picture `phosphor play` writes for the same frames, physics included.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

#include "io/image_io.h"
#include "tests/cli/cli_runner.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

// SDL keeps a D-Bus connection and the X11 libraries it dlopen()s hold small allocations
// that are never freed (libdbus-1 and unloaded modules, not phosphor's memory), so the
// sanitizer build checks the view process for memory errors but not for leaks.
std::string sdl_child_env() {
  const char* asan = std::getenv("ASAN_OPTIONS");
  return "ASAN_OPTIONS=" + std::string(asan && *asan ? std::string(asan) + ":" : "") + "detect_leaks=0 ";
}

TEST(View, TheWindowShowsWhatPlayWrites) {
  const fs::path dir = fs::temp_directory_path() / ("phosphor_view_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string images;
  for (int i = 0; i < 3; ++i) {
    Frame<uint8_t> img(40, 30, 1, 0);
    for (int y = 10; y < 20; ++y)
      for (int x = 5 + 10 * i; x < 12 + 10 * i; ++x) img.at(x, y) = 255;
    const std::string p = (dir / ("f" + std::to_string(i) + ".pgm")).string();
    write_pgm(p, img, 255);
    images += " " + p;
  }
  const std::string display = " --display " + std::string(PHOSPHOR_SOURCE) + "/docs/displays/crt32-small.json";
  testing::CommandResult r = testing::run_phosphor("play" + images + display + " --physics --scale 3 --out " +
                                                   (dir / "play").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = testing::run_command("env " + sdl_child_env() + XVFB_RUN + " -a " + PHOSPHOR_BIN + " view" + images + display +
                           " --physics --scale 3 --frames 3 --fps 100 --screenshot " + (dir / "shot.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("press Esc or q"), std::string::npos) << r.output;
  const RawImage shot = read_png((dir / "shot.png").string());
  const RawImage want = read_png((dir / "play" / "screen-0003.png").string());
  ASSERT_EQ(shot.samples.width(), want.samples.width());
  ASSERT_EQ(shot.samples.height(), want.samples.height());
  EXPECT_TRUE(shot.samples == want.samples) << "window contents differ from screen-0003.png";
  fs::remove_all(dir);
}

TEST(View, WithoutAnXServerItFailsClearly) {
  const testing::CommandResult r = testing::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + sdl_child_env() +
                                                       "SDL_VIDEODRIVER=x11 " + std::string(PHOSPHOR_BIN) +
                                                       " view --display ssd1306-128x64 --frames 1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("graphical session"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace phosphor
