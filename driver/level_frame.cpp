#include "driver/level_frame.h"

#include <algorithm>
#include <cstring>

namespace phosphor {

std::optional<Rect> damage(const LevelFrame& previous, const LevelFrame& current) {
  if (previous.width() != current.width() || previous.height() != current.height() ||
      previous.channels() != current.channels()) {
    return Rect{0, 0, current.width(), current.height()};
  }
  int x0 = current.width(), x1 = -1, y0 = current.height(), y1 = -1;
  // Samples per row: a colour frame interleaves its channels, a pixel differs when any does.
  const int channels = current.channels();
  const int n = current.width() * channels;
  for (int y = 0; y < current.height(); ++y) {
    const uint8_t* a = previous.row(y);
    const uint8_t* b = current.row(y);
    if (std::memcmp(a, b, n) == 0) continue;
    y0 = std::min(y0, y);
    y1 = y;
    int l = 0;
    while (a[l] == b[l]) ++l;
    int r = n - 1;
    while (a[r] == b[r]) --r;
    x0 = std::min(x0, l / channels);
    x1 = std::max(x1, r / channels);
  }
  if (y1 < 0) return std::nullopt;
  return Rect{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace phosphor
