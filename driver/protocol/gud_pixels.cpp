#include "driver/protocol/gud_pixels.h"

#include <string>

#include "driver/error.h"
#include "driver/protocol/gud.h"

namespace phosphor::gud {

uint32_t wire_from_level(int level, int levels, int bits) {
  if (levels <= 1) return 0;
  const uint64_t full = (uint64_t{1} << bits) - 1;
  return static_cast<uint32_t>((static_cast<uint64_t>(level) * full + (levels - 1) / 2) / (levels - 1));
}

int level_from_wire(uint32_t value, int levels, int bits) {
  if (levels <= 1) return 0;
  const uint64_t full = (uint64_t{1} << bits) - 1;
  return static_cast<int>((static_cast<uint64_t>(value) * (levels - 1) + full / 2) / full);
}

uint8_t r8_from_level(int level, int levels) { return static_cast<uint8_t>(wire_from_level(level, levels, 8)); }

int level_from_r8(uint8_t value, int levels) { return level_from_wire(value, levels, 8); }

std::optional<ColourFields> colour_fields(uint8_t format) {
  switch (format) {
    case kFormatXrgb1111: return ColourFields{{1, 1, 1}, {2, 1, 0}};
    case kFormatRgb332: return ColourFields{{3, 3, 2}, {5, 2, 0}};
    case kFormatRgb565: return ColourFields{{5, 6, 5}, {11, 5, 0}};
    case kFormatRgb888:
    case kFormatXrgb8888: return ColourFields{{8, 8, 8}, {16, 8, 0}};
    case kFormatArgb8888: return ColourFields{{8, 8, 8}, {16, 8, 0}, 0xff000000u};
  }
  return std::nullopt;
}

bool is_colour_format(uint8_t format) { return colour_fields(format).has_value(); }

namespace {

// Each channel's level → field lookup, so a pixel is three table reads and ORs.
struct ChannelTables {
  std::vector<uint32_t> to_wire[3];
  ChannelTables(const ColourFields& f, const std::vector<int>& levels) {
    for (int c = 0; c < 3; ++c) {
      to_wire[c].resize(256);
      for (int k = 0; k < 256; ++k) {
        const int level = k < levels[c] ? k : levels[c] - 1;
        to_wire[c][k] = wire_from_level(level, levels[c], f.bits[c]) << f.shift[c];
      }
    }
  }
};

void pack_colour(const LevelFrame& frame, const std::vector<int>& levels, const Rect& rect, uint8_t format,
                 size_t pitch, std::vector<uint8_t>& out) {
  const ColourFields f = *colour_fields(format);
  const ChannelTables t(f, levels);
  const int bytes = format_bits_per_pixel(format) / 8;  // 0: two pixels a byte (XRGB1111)
  for (int y = 0; y < rect.height; ++y) {
    const uint8_t* src = frame.row(rect.y + y) + static_cast<size_t>(rect.x) * 3;
    uint8_t* dst = out.data() + pitch * static_cast<size_t>(y);
    for (int x = 0; x < rect.width; ++x) {
      const uint32_t v = f.fixed | t.to_wire[0][src[3 * x]] | t.to_wire[1][src[3 * x + 1]] | t.to_wire[2][src[3 * x + 2]];
      if (bytes == 0) {
        dst[x >> 1] |= static_cast<uint8_t>(v << ((x & 1) ? 0 : 4));  // high nibble first
      } else {
        for (int b = 0; b < bytes; ++b) dst[static_cast<size_t>(x) * bytes + b] = static_cast<uint8_t>(v >> (8 * b));
      }
    }
  }
}

void unpack_colour(std::span<const uint8_t> bytes_in, const std::vector<int>& levels, const Rect& rect,
                   uint8_t format, size_t pitch, LevelFrame& frame) {
  const ColourFields f = *colour_fields(format);
  const int bytes = format_bits_per_pixel(format) / 8;
  for (int y = 0; y < rect.height; ++y) {
    const uint8_t* src = bytes_in.data() + pitch * static_cast<size_t>(y);
    uint8_t* dst = frame.row(rect.y + y) + static_cast<size_t>(rect.x) * 3;
    for (int x = 0; x < rect.width; ++x) {
      uint32_t v = 0;
      if (bytes == 0) {
        v = (src[x >> 1] >> ((x & 1) ? 0 : 4)) & 0x0fu;
      } else {
        for (int b = 0; b < bytes; ++b) v |= static_cast<uint32_t>(src[static_cast<size_t>(x) * bytes + b]) << (8 * b);
      }
      for (int c = 0; c < 3; ++c) {
        const uint32_t field = (v >> f.shift[c]) & ((1u << f.bits[c]) - 1u);
        dst[3 * x + c] = static_cast<uint8_t>(level_from_wire(field, levels[c], f.bits[c]));
      }
    }
  }
}

bool channels_fit(const LevelFrame& frame, const std::vector<int>& levels, uint8_t format) {
  const size_t want = is_colour_format(format) ? 3 : 1;
  return levels.size() == want && static_cast<size_t>(frame.channels()) == want;
}

}  // namespace

std::vector<uint8_t> pack_rect(const LevelFrame& frame, const std::vector<int>& levels, const Rect& rect,
                               uint8_t format) {
  const size_t pitch = format_pitch(format, static_cast<uint32_t>(rect.width));
  std::vector<uint8_t> out(pitch * static_cast<size_t>(rect.height), 0);
  if (!channels_fit(frame, levels, format)) {
    throw Error(ErrorCode::kInternal, "a frame of " + std::to_string(frame.channels()) + " channel(s) cannot be sent as " +
                                          std::string(format_name(format)) + "; the host chose a format that does not fit");
  }
  if (is_colour_format(format)) {
    pack_colour(frame, levels, rect, format, pitch, out);
  } else if (format == kFormatR1) {
    for (int y = 0; y < rect.height; ++y) {
      const uint8_t* src = frame.row(rect.y + y) + rect.x;
      uint8_t* dst = out.data() + pitch * static_cast<size_t>(y);
      for (int x = 0; x < rect.width; ++x) {
        if (src[x] != 0) dst[x >> 3] |= static_cast<uint8_t>(0x80u >> (x & 7));
      }
    }
  } else if (format == kFormatR8) {
    uint8_t table[256];
    for (int k = 0; k < 256; ++k) table[k] = r8_from_level(k < levels[0] ? k : levels[0] - 1, levels[0]);
    for (int y = 0; y < rect.height; ++y) {
      const uint8_t* src = frame.row(rect.y + y) + rect.x;
      uint8_t* dst = out.data() + pitch * static_cast<size_t>(y);
      for (int x = 0; x < rect.width; ++x) dst[x] = table[src[x]];
    }
  }
  return out;
}

bool unpack_rect(std::span<const uint8_t> bytes, const std::vector<int>& levels, const Rect& rect, uint8_t format,
                 LevelFrame& frame) {
  if (format != kFormatR1 && format != kFormatR8 && !is_colour_format(format)) return false;
  if (!channels_fit(frame, levels, format)) return false;
  const size_t pitch = format_pitch(format, static_cast<uint32_t>(rect.width));
  if (bytes.size() != pitch * static_cast<size_t>(rect.height)) return false;
  if (is_colour_format(format)) {
    unpack_colour(bytes, levels, rect, format, pitch, frame);
    return true;
  }
  for (int y = 0; y < rect.height; ++y) {
    const uint8_t* src = bytes.data() + pitch * static_cast<size_t>(y);
    uint8_t* dst = frame.row(rect.y + y) + rect.x;
    if (format == kFormatR1) {
      for (int x = 0; x < rect.width; ++x) dst[x] = (src[x >> 3] >> (7 - (x & 7))) & 1;
    } else {
      for (int x = 0; x < rect.width; ++x) dst[x] = static_cast<uint8_t>(level_from_r8(src[x], levels[0]));
    }
  }
  return true;
}

}  // namespace phosphor::gud
