// `phosphor view` under a virtual X server (Xvfb): the live window shows exactly the
// picture `phosphor play` writes for the same frames, physics included.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

#include "io/image_io.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

int run(const std::string& cmd, std::string* output) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) output->append(buf.data(), n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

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
  std::string out;
  ASSERT_EQ(run(std::string(PHOSPHOR_BIN) + " play" + images + display + " --physics --scale 3 --out " +
                    (dir / "play").string(), &out), 0) << out;
  out.clear();
  ASSERT_EQ(run("env " + sdl_child_env() + XVFB_RUN + " -a " + PHOSPHOR_BIN + " view" + images + display +
                    " --physics --scale 3 --frames 3 --fps 100 --screenshot " + (dir / "shot.png").string(), &out), 0)
      << out;
  EXPECT_NE(out.find("press Esc or q"), std::string::npos) << out;
  const RawImage shot = read_png((dir / "shot.png").string());
  const RawImage want = read_png((dir / "play" / "screen-0003.png").string());
  ASSERT_EQ(shot.samples.width(), want.samples.width());
  ASSERT_EQ(shot.samples.height(), want.samples.height());
  EXPECT_TRUE(shot.samples == want.samples) << "window contents differ from screen-0003.png";
  fs::remove_all(dir);
}

TEST(View, WithoutAnXServerItFailsClearly) {
  std::string out;
  const int rc = run("env -u DISPLAY -u WAYLAND_DISPLAY " + sdl_child_env() + "SDL_VIDEODRIVER=x11 " + std::string(PHOSPHOR_BIN) +
                         " view --display ssd1306-128x64 --frames 1", &out);
  EXPECT_NE(rc, 0);
  EXPECT_NE(out.find("graphical session"), std::string::npos) << out;
}

}  // namespace
}  // namespace phosphor
