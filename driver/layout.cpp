#include "driver/layout.h"

#include "driver/display_spec.h"

namespace phosphor {

int packed_row_bytes(const DisplaySpec& spec) {
  if (spec.layout.order == MemoryOrder::kVerticalPages) return spec.width;
  return static_cast<int>((static_cast<long>(spec.width) * spec.layout.bits_per_pixel + 7) / 8);
}

int row_pitch(const DisplaySpec& spec) {
  return spec.layout.pitch_bytes ? spec.layout.pitch_bytes : packed_row_bytes(spec);
}

int line_record_bytes(const DisplaySpec& spec) { return 1 + row_pitch(spec) + 1; }

size_t plane_size(const DisplaySpec& spec) {
  const size_t h = static_cast<size_t>(spec.height);
  switch (spec.layout.order) {
    case MemoryOrder::kRowMajor:
    case MemoryOrder::kTwoPlane: return static_cast<size_t>(row_pitch(spec)) * h;
    case MemoryOrder::kVerticalPages: return static_cast<size_t>(row_pitch(spec)) * ((h + 7) / 8);
    case MemoryOrder::kLineAddressed: return static_cast<size_t>(line_record_bytes(spec)) * h;
  }
  return 0;
}

size_t framebuffer_size(const DisplaySpec& spec) {
  return plane_size(spec) * (spec.layout.order == MemoryOrder::kTwoPlane ? 2 : 1);
}

PixelLocation locate_pixel(const DisplaySpec& spec, int x, int y, Plane plane) {
  const int bpp = spec.layout.bits_per_pixel;
  const bool msb = spec.layout.bit_order == BitOrder::kMsbFirst;
  PixelLocation loc;
  loc.bits = bpp;
  size_t row_start = 0;
  switch (spec.layout.order) {
    case MemoryOrder::kVerticalPages:
      loc.byte = static_cast<size_t>(y / 8) * row_pitch(spec) + x;
      loc.shift = msb ? 7 - (y % 8) : y % 8;
      return loc;
    case MemoryOrder::kRowMajor: row_start = static_cast<size_t>(y) * row_pitch(spec); break;
    case MemoryOrder::kLineAddressed:
      row_start = static_cast<size_t>(y) * line_record_bytes(spec) + 1;
      break;
    case MemoryOrder::kTwoPlane:
      row_start = static_cast<size_t>(y) * row_pitch(spec) +
                  (plane == Plane::kCurrent ? plane_size(spec) : 0);
      break;
  }
  if (bpp >= 8) {
    loc.byte = row_start + static_cast<size_t>(x) * (bpp / 8);
    return loc;
  }
  const int per_byte = 8 / bpp;
  const int slot = x % per_byte;
  loc.byte = row_start + x / per_byte;
  loc.shift = msb ? 8 - bpp * (slot + 1) : bpp * slot;
  return loc;
}

}  // namespace phosphor
