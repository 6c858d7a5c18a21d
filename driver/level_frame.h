// LevelFrame: one level number k per device pixel, the quantizer's output and the
// driver's input; Rect and damage say which part of it changed.
#pragma once

#include <cstdint>
#include <optional>

#include "driver/frame.h"

namespace phosphor {

using LevelFrame = Frame<uint8_t>;  // single channel, values 0..L-1

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const Rect&) const = default;
};

// The smallest rectangle holding every pixel that differs between the two frames;
// nullopt when they are identical. Frames of different sizes are wholly damaged.
std::optional<Rect> damage(const LevelFrame& previous, const LevelFrame& current);

}  // namespace phosphor
