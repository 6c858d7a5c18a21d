// Frame encoding: level numbers → stored values (the display's storage mode) → bytes in
// the display's framebuffer layout, and the exact inverse.
#pragma once

#include <cstdint>
#include <vector>

#include "driver/display_spec.h"
#include "driver/level_frame.h"

namespace phosphor {

// Bytes one framebuffer row occupies (the pitch).
int row_pitch(const DisplaySpec& spec);
// Bytes the whole framebuffer occupies.
size_t framebuffer_size(const DisplaySpec& spec);

// The value stored in memory for level k under the display's storage mode.
uint32_t stored_value(const DisplaySpec& spec, int level);
// The level whose stored value is `value`; throws Error(kInvalidInput) when none is.
int level_of_stored(const DisplaySpec& spec, uint32_t value);

// Packs a LevelFrame of the display's size into framebuffer bytes; padding bytes are 0.
std::vector<uint8_t> encode(const DisplaySpec& spec, const LevelFrame& levels);
// Unpacks framebuffer bytes back into level numbers.
LevelFrame decode(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer);

}  // namespace phosphor
