// Level numbers ↔ GUD wire pixels (R1, R8), for one rectangle of a frame. The host packs
// with these and the simulated display unpacks with them, so both sides agree bit for bit.
//
// R1 (bilevel displays): 8 pixels a byte, the leftmost in the MSB, 1 = on; every row of the
// rectangle starts on a byte boundary (pitch = ceil(width/8)), as gud_pipe.c packs it.
// R8 (3..256 levels): one byte a pixel holding the level scaled to 0..255,
// round(k·255/(L−1)); the display maps it back with round(v·(L−1)/255), exact for L ≤ 256.
// A four-level display therefore travels as R8 (GUD has no 2-bit grey).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "driver/level_frame.h"

namespace phosphor::gud {

uint8_t r8_from_level(int level, int levels);
int level_from_r8(uint8_t value, int levels);

// The rectangle of `frame` (levels 0..levels-1) in `format` (kFormatR1 or kFormatR8),
// pitch·height bytes. `rect` must lie inside the frame.
std::vector<uint8_t> pack_rect(const LevelFrame& frame, int levels, const Rect& rect, uint8_t format);
// Writes wire bytes for `rect` into `frame`; false (frame untouched) when the byte count is
// not pitch·height or the format is not R1/R8.
bool unpack_rect(std::span<const uint8_t> bytes, int levels, const Rect& rect, uint8_t format,
                 LevelFrame& frame);

}  // namespace phosphor::gud
