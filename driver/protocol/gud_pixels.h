// Level numbers ↔ GUD wire pixels, for one rectangle of a frame. The host packs with these
// and the simulated display unpacks with them, so both sides agree bit for bit.
//
// Grey (one channel):
//   R1 (bilevel displays): 8 pixels a byte, the leftmost in the MSB, 1 = on; every row of the
//   rectangle starts on a byte boundary (pitch = ceil(width/8)), as gud_pipe.c packs it.
//   R8 (3..256 levels): one byte a pixel holding the level scaled to 0..255.
//   A four-level display therefore travels as R8 (GUD has no 2-bit grey).
// Colour (three channels r, g, b, each its own level count):
//   XRGB1111 (4 bpp, 2 px a byte, high nibble first, nibble 0RGB), RGB332 (8 bpp), RGB565
//   (16 bpp LE), RGB888 (24 bpp LE: bytes b, g, r), XRGB8888 and ARGB8888 (32 bpp LE:
//   bytes b, g, r, x/a; alpha sent as 0xff, opaque).
// Every field carries a level k of L scaled to the field's n bits, round(k·(2^n−1)/(L−1)),
// and comes back as round(v·(L−1)/(2^n−1)): exact whenever L <= 2^n, and the identity when
// L = 2^n (RGB565's 32/64/32 levels travel as they are).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "driver/level_frame.h"

namespace phosphor::gud {

// A level scaled into an n-bit wire field, and back (levels <= 2^bits for exactness).
uint32_t wire_from_level(int level, int levels, int bits);
int level_from_wire(uint32_t value, int levels, int bits);
uint8_t r8_from_level(int level, int levels);
int level_from_r8(uint8_t value, int levels);

// Where r, g, b lie in a colour format's pixel value; nullopt for grey and unknown codes.
struct ColourFields {
  int bits[3];
  int shift[3];
  uint32_t fixed = 0;  // bits always set (ARGB8888's opaque alpha)
};
std::optional<ColourFields> colour_fields(uint8_t format);
bool is_colour_format(uint8_t format);

// The rectangle of `frame` in `format`, pitch·height bytes. `levels` holds the level count
// of each of the frame's channels: one for R1/R8, three (r, g, b) for the colour formats.
// `rect` must lie inside the frame; a frame whose channels do not match the format is an
// Error(kInternal) (the host chooses the format from the display).
std::vector<uint8_t> pack_rect(const LevelFrame& frame, const std::vector<int>& levels, const Rect& rect,
                               uint8_t format);
// Writes wire bytes for `rect` into `frame`; false (frame untouched) when the byte count is
// not pitch·height, the format is not one of the above or its channels are not the frame's.
bool unpack_rect(std::span<const uint8_t> bytes, const std::vector<int>& levels, const Rect& rect, uint8_t format,
                 LevelFrame& frame);

}  // namespace phosphor::gud
