#include "driver/protocol/gud_pixels.h"

#include "driver/protocol/gud.h"

namespace phosphor::gud {

uint8_t r8_from_level(int level, int levels) {
  if (levels <= 1) return 0;
  return static_cast<uint8_t>((level * 255 + (levels - 1) / 2) / (levels - 1));
}

int level_from_r8(uint8_t value, int levels) {
  if (levels <= 1) return 0;
  return (value * (levels - 1) + 127) / 255;
}

std::vector<uint8_t> pack_rect(const LevelFrame& frame, int levels, const Rect& rect, uint8_t format) {
  const size_t pitch = format_pitch(format, static_cast<uint32_t>(rect.width));
  std::vector<uint8_t> out(pitch * static_cast<size_t>(rect.height), 0);
  if (format == kFormatR1) {
    for (int y = 0; y < rect.height; ++y) {
      const uint8_t* src = frame.row(rect.y + y) + rect.x;
      uint8_t* dst = out.data() + pitch * static_cast<size_t>(y);
      for (int x = 0; x < rect.width; ++x) {
        if (src[x] != 0) dst[x >> 3] |= static_cast<uint8_t>(0x80u >> (x & 7));
      }
    }
  } else if (format == kFormatR8) {
    uint8_t table[256];
    for (int k = 0; k < 256; ++k) table[k] = r8_from_level(k < levels ? k : levels - 1, levels);
    for (int y = 0; y < rect.height; ++y) {
      const uint8_t* src = frame.row(rect.y + y) + rect.x;
      uint8_t* dst = out.data() + pitch * static_cast<size_t>(y);
      for (int x = 0; x < rect.width; ++x) dst[x] = table[src[x]];
    }
  }
  return out;
}

bool unpack_rect(std::span<const uint8_t> bytes, int levels, const Rect& rect, uint8_t format,
                 LevelFrame& frame) {
  if (format != kFormatR1 && format != kFormatR8) return false;
  const size_t pitch = format_pitch(format, static_cast<uint32_t>(rect.width));
  if (bytes.size() != pitch * static_cast<size_t>(rect.height)) return false;
  for (int y = 0; y < rect.height; ++y) {
    const uint8_t* src = bytes.data() + pitch * static_cast<size_t>(y);
    uint8_t* dst = frame.row(rect.y + y) + rect.x;
    if (format == kFormatR1) {
      for (int x = 0; x < rect.width; ++x) dst[x] = (src[x >> 3] >> (7 - (x & 7))) & 1;
    } else {
      for (int x = 0; x < rect.width; ++x) dst[x] = static_cast<uint8_t>(level_from_r8(src[x], levels));
    }
  }
  return true;
}

}  // namespace phosphor::gud
