// The displays and frame pairs both USB benchmarks push (GUD and HID), so their lines
// compare like with like.
#pragma once

#include "driver/display_spec.h"
#include "driver/level_frame.h"
#include "tests/testing/gud_fixtures.h"

namespace phosphor::bench {

// The three display shapes of issue 6, by benchmark argument.
inline DisplaySpec shape(int which) {
  switch (which) {
    case 0: return testing::oled_128x64();    // 1 bit per pixel (GUD R1)
    case 1: return testing::paper_800x480();  // 1 bit per pixel (GUD R1)
    default: return testing::crt_1024x768();  // 8 bits per pixel (GUD R8)
  }
}

// Two frames the benchmark alternates between: wholly different for full-frame runs, or
// differing only inside `damage` (a 32x16 cursor-sized rectangle mid-screen).
struct FramePair {
  LevelFrame a, b;
  Rect full, damage;
};

inline FramePair frame_pair(const DisplaySpec& spec, bool small_damage) {
  FramePair p;
  p.a = testing::test_pattern(spec.width, spec.height, spec.level_count(), 1);
  p.b = testing::test_pattern(spec.width, spec.height, spec.level_count(), 2);
  p.full = Rect{0, 0, spec.width, spec.height};
  p.damage = small_damage ? Rect{spec.width / 2, spec.height / 2, 32, 16} : p.full;
  if (small_damage) {
    p.b = p.a;
    for (int y = p.damage.y; y < p.damage.y + p.damage.height; ++y)
      for (int x = p.damage.x; x < p.damage.x + p.damage.width; ++x)
        p.b.at(x, y) = static_cast<uint8_t>((p.a.at(x, y) + 1) % spec.level_count());
  }
  return p;
}

}  // namespace phosphor::bench
