// Frame sizes from 1×1 to the documented maximum, and one past it.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sys/resource.h>
#include <unistd.h>

#include "driver/error.h"
#include "driver/limits.h"
#include "host/quantize/quantizer.h"
#include "host/shade/renderer.h"
#include "io/image_io.h"
#include "tests/stability/stability_case.h"

namespace phosphor::stability {

namespace {

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

Outcome frame_sizes() {
  Checker c;
  const LevelTable t = LevelTable::linear(4);
  size_t overhang = 0;
  for (auto [w, h] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{1, 2}, std::pair{kMaxFrameWidth, 1},
                      std::pair{1, kMaxFrameHeight}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    const Frame<float> f = shade::render(shade::default_scene(), w, h);
    bool finite = true;
    for (float v : f.samples()) finite = finite && std::isfinite(v) && v >= 0;
    c.require(finite, size + ": NaN/inf/negative in the rendered frame");
    for (const auto& m : quantize::methods()) {
      // A resolution-expanding method gets the scene at 1/n of the size, as in the pipeline.
      const int n = m.expand;
      const int sw = (w + n - 1) / n, sh = (h + n - 1) / n;
      const Frame<float> input = n > 1 ? shade::render(shade::default_scene(), sw, sh) : f;
      if (static_cast<long>(sw) * n > kMaxFrameWidth || static_cast<long>(sh) * n > kMaxFrameHeight) {
        // Its whole cells would overhang the limit before cropping: a limit error is the
        // expected outcome, not a crash.
        try {
          m.run(input, t, quantize::Options{});
          c.require(false, m.name + " " + size + ": output past the limit was allocated");
        } catch (const Error& e) {
          c.require(e.code() == ErrorCode::kLimit, m.name + " " + size + ": not a limit error");
          ++overhang;
        }
        continue;
      }
      const LevelFrame levels = quantize::crop(m.run(input, t, quantize::Options{}), w, h);
      bool valid = levels.width() == w && levels.height() == h;
      for (uint8_t k : levels.samples()) valid = valid && k < t.levels();
      c.require(valid, m.name + " " + size + ": wrong size or level");
    }
  }
  c.note("1x1, 2x1, 1x2, " + std::to_string(kMaxFrameWidth) + "x1 and 1x" + std::to_string(kMaxFrameHeight) +
         " shaded and quantized by every method" +
         (overhang ? " (" + std::to_string(overhang) +
                         " expanding-cell runs whose whole cells would pass 16384: limit error)"
                   : std::string()));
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
  const std::string max_pfm = dir + "/phosphor-stability-" + std::to_string(getpid()) + "-max.pfm";
  std::ofstream(max_pfm) << "PF\n16384 16384\n-1\n";
  const long rss_before = peak_rss_kib();
  for (const std::string& p : {past, max, max_pfm}) {
    try {
      if (p == max_pfm) read_pfm(p);
      else read_pnm(p);
      c.require(false, p + " was read");
    } catch (const Error& e) {
      c.require(std::string(e.what()).find(p) != std::string::npos, "error does not name the file");
      ++refused;
    }
  }
  const long grown_mib = (peak_rss_kib() - rss_before) / 1024;
  c.require(grown_mib < 64, "refusing an empty 16384x16384 file raised the peak memory by " +
                                std::to_string(grown_mib) + " MiB: the pixels were allocated first");
  std::filesystem::remove(past);
  std::filesystem::remove(max);
  std::filesystem::remove(max_pfm);
  c.note(std::to_string(refused) + " sizes past the limit (frames and image headers) refused with the limit "
         "stated, without allocating the claimed pixels; the full 16384x16384 frame (1 GiB of float) is not allocated by the suite");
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
