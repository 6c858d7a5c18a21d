// Frame sizes from 1×1 to the documented maximum, and one past it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "driver/error.h"
#include "driver/limits.h"
#include "host/quantize/quantizer.h"
#include "host/shade/renderer.h"
#include "io/image_io.h"
#include "tests/stability/stability_case.h"

namespace phosphor::stability {

namespace {

Outcome frame_sizes() {
  Checker c;
  const LevelTable t = LevelTable::linear(4);
  for (auto [w, h] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{1, 2}, std::pair{kMaxFrameWidth, 1},
                      std::pair{1, kMaxFrameHeight}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    const Frame<float> f = shade::render(shade::default_scene(), w, h);
    bool finite = true;
    for (float v : f.samples()) finite = finite && std::isfinite(v) && v >= 0;
    c.require(finite, size + ": NaN/inf/negative in the rendered frame");
    for (const auto& m : quantize::methods()) {
      const LevelFrame levels = m.run(f, t, quantize::Options{});
      c.require(levels.width() == w && levels.height() == h, m.name + " " + size + ": wrong size");
    }
  }
  c.note("1x1, 2x1, 1x2, " + std::to_string(kMaxFrameWidth) + "x1 and 1x" + std::to_string(kMaxFrameHeight) +
         " shaded and quantized");
  size_t refused = 0;
  for (auto [w, h] : {std::pair{kMaxFrameWidth + 1, 1}, std::pair{1, kMaxFrameHeight + 1}, std::pair{0, 1},
                      std::pair{1, -1}}) {
    try {
      shade::render(shade::default_scene(), w, h);
      c.require(false, std::to_string(w) + "x" + std::to_string(h) + " was rendered");
    } catch (const Error& e) {
      c.require(e.code() == ErrorCode::kLimit, "not a limit error");
      c.require(std::string(e.what()).find("16384x16384") != std::string::npos, "error does not state the limit");
      ++refused;
    }
  }
  // A file that claims one past the maximum, and one that claims the maximum but holds no
  // pixels: both refused before their pixels are allocated.
  const std::string dir = std::filesystem::temp_directory_path();
  const std::string past = dir + "/phosphor-stability-" + std::to_string(getpid()) + "-past.pgm";
  const std::string max = dir + "/phosphor-stability-" + std::to_string(getpid()) + "-max.pgm";
  std::ofstream(past) << "P5\n16385 1\n255\n" << 'x';
  std::ofstream(max) << "P5\n16384 16384\n65535\n";
  for (const std::string& p : {past, max}) {
    try {
      read_pnm(p);
      c.require(false, p + " was read");
    } catch (const Error& e) {
      c.require(std::string(e.what()).find(p) != std::string::npos, "error does not name the file");
      ++refused;
    }
  }
  std::filesystem::remove(past);
  std::filesystem::remove(max);
  c.note(std::to_string(refused) + " sizes past the limit (frames and image headers) refused with the limit "
         "stated; the full 16384x16384 frame (1 GiB of float) is not allocated by the suite");
  return c.outcome();
}

}  // namespace

std::vector<Case> limit_cases() {
  return {
      {"FrameSize1x1ToMax", "frames from 1×1 to the documented maximum, and one past it",
       "1×1 … 16384 wide or high: shaded and quantized, finite; 16385 or 0: clear error stating 16384x16384",
       frame_sizes},
  };
}

}  // namespace phosphor::stability
