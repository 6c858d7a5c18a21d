// Displays and frames shared by the GUD tests and benchmarks.
#pragma once

#include <cstdint>
#include <string>

#include "driver/display_spec.h"
#include "driver/level_frame.h"

namespace phosphor::testing {

// A level-number display of the given size and level count, packed at the narrowest
// width that holds a level (1, 2, 4 or 8 bits).
inline DisplaySpec test_display(const std::string& name, int width, int height, int levels) {
  DisplaySpec s;
  s.name = name;
  s.description = "test display";
  s.width = width;
  s.height = height;
  s.levels = LevelTable::linear(levels);
  s.storage = StorageMode::kLevelNumber;
  const int bpp = levels <= 2 ? 1 : levels <= 4 ? 2 : levels <= 16 ? 4 : 8;
  s.layout = FramebufferLayout{bpp, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
  return s;
}

inline DisplaySpec oled_128x64() { return test_display("test-bilevel-128x64", 128, 64, 2); }
inline DisplaySpec paper_800x480() { return test_display("test-bilevel-800x480", 800, 480, 2); }
inline DisplaySpec epd4_800x480() { return test_display("test-4level-800x480", 800, 480, 4); }
inline DisplaySpec crt_1024x768() { return test_display("test-256level-1024x768", 1024, 768, 256); }

// A deterministic frame using every level (xorshift noise over gradients).
inline LevelFrame test_pattern(int width, int height, int levels, uint32_t seed = 1) {
  LevelFrame f(width, height, 1, 0);
  uint32_t s = seed * 2654435761u + 1;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      s ^= s << 13;
      s ^= s >> 17;
      s ^= s << 5;
      const int v = (x + 2 * y + static_cast<int>(s % 7)) % levels;
      f.at(x, y) = static_cast<uint8_t>(v);
    }
  }
  return f;
}

// A colour frame (r, g, b) using every level of each count, from test_pattern's noise.
inline LevelFrame colour_test_pattern(int width, int height, const int (&levels)[3], uint32_t seed = 1) {
  LevelFrame f(width, height, 3, 0);
  for (int c = 0; c < 3; ++c) {
    const LevelFrame plane = test_pattern(width, height, levels[c], seed + 101 * static_cast<uint32_t>(c));
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) f.at(x, y, c) = plane.at((x * 5 + c) % width, y);
  }
  return f;
}

}  // namespace phosphor::testing
