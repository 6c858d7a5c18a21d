// Framebuffer layouts: where each pixel's stored value lies in device memory.
//
// Row-major packed rows (1/2/4/8 bpp MSB- or LSB-first, 16/32 bpp big- or little-endian,
// any pitch the device chooses), SSD1306 vertical pages, Sharp memory-LCD line records,
// and the two RAM planes (previous, current) of an e-paper controller.
#pragma once

#include <cstddef>
#include <cstdint>

namespace phosphor {

struct DisplaySpec;

enum class Plane { kCurrent, kPrevious };

// Bytes one row's packed pixels need, without padding.
int packed_row_bytes(const DisplaySpec& spec);
// Bytes one framebuffer row occupies (the pitch). For vertical pages: the page stride;
// for line-addressed: the row data bytes of a line record.
int row_pitch(const DisplaySpec& spec);
// Bytes of one line record of a line-addressed layout (address + data + dummy).
int line_record_bytes(const DisplaySpec& spec);
// Bytes of one plane; the whole framebuffer for all layouts but two-plane.
size_t plane_size(const DisplaySpec& spec);
// Bytes the whole framebuffer occupies.
size_t framebuffer_size(const DisplaySpec& spec);

// Where pixel (x, y) lies: the first byte, and for pixels narrower than a byte the
// shift of its lowest bit within that byte. For 16/32-bit pixels `bits` bytes/8 follow.
struct PixelLocation {
  size_t byte = 0;
  int shift = 0;
  int bits = 1;
};
// For line-addressed layouts: the location as encode() writes it, line y in record y.
PixelLocation locate_pixel(const DisplaySpec& spec, int x, int y, Plane plane = Plane::kCurrent);

}  // namespace phosphor
