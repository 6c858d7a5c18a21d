// Frame encoding: level numbers → stored values (the display's storage mode) → bytes in
// the display's framebuffer layout, and the exact inverse.
#pragma once

#include <cstdint>
#include <vector>

#include "driver/display_spec.h"
#include "driver/layout.h"
#include "driver/level_frame.h"
#include "driver/storage.h"

namespace phosphor {

// (row_pitch and framebuffer_size are declared in driver/layout.h.)

// The value stored in memory for level k under the display's storage mode.
uint32_t stored_value(const DisplaySpec& spec, int level);
// The level whose stored value is `value`; throws Error(kInvalidInput) when none is.
int level_of_stored(const DisplaySpec& spec, uint32_t value);

// Packs a LevelFrame of the display's size into framebuffer bytes; padding bytes are 0.
// A colour display takes one channel per component (r, g, b: each its own level number)
// and packs them into each pixel's bit fields; `decode` gives the same channels back.
// A two-plane display gets `levels` as its current image and, as its previous image,
// the panel after a clear: every pixel at the brightest level (white paper).
std::vector<uint8_t> encode(const DisplaySpec& spec, const LevelFrame& levels);
// Two-plane displays: both images, as the driver writes them before a refresh. Other
// layouts have one plane and throw Error(kInvalidInput) here.
std::vector<uint8_t> encode(const DisplaySpec& spec, const LevelFrame& current,
                            const LevelFrame& previous);
// Unpacks framebuffer bytes back into level numbers (the current plane).
LevelFrame decode(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer);
// One plane of a two-plane framebuffer (kCurrent for every other layout).
LevelFrame decode_plane(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer,
                        Plane plane);
// The raw stored value of one pixel (no level check), for diagnostics and the simulator.
uint32_t read_stored(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer, int x,
                     int y, Plane plane = Plane::kCurrent);

}  // namespace phosphor
