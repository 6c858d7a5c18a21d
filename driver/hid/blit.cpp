#include "driver/hid/blit.h"

#include <algorithm>
#include <string>

#include "driver/error.h"
#include "driver/hid/report_bits.h"

namespace phosphor::hid {
namespace {
void check_depth(int bits_per_pixel) {
  if (!protocol::is_supported_bit_depth(static_cast<uint32_t>(bits_per_pixel))) {
    throw Error(ErrorCode::kInternal, "blit at " + std::to_string(bits_per_pixel) + " bits per pixel");
  }
}
// Bit position of column `i` (0 = left edge of the blit) inside its row, MSB first.
inline void locate(int i, int bpp, size_t& byte, int& shift) {
  const size_t bit = static_cast<size_t>(i) * bpp;
  byte = bit / 8;
  shift = 8 - bpp - static_cast<int>(bit % 8);
}
}  // namespace

std::vector<Rect> plan_blits(const Rect& area, int bits_per_pixel, size_t capacity_bytes) {
  check_depth(bits_per_pixel);
  if (capacity_bytes == 0) throw Error(ErrorCode::kInternal, "blit capacity of 0 bytes");
  std::vector<Rect> out;
  if (area.empty()) return out;
  const size_t row_bytes = protocol::blit_row_bytes(static_cast<uint32_t>(area.width), bits_per_pixel);
  if (row_bytes <= capacity_bytes) {
    const int rows = static_cast<int>(std::min<size_t>(capacity_bytes / row_bytes, static_cast<size_t>(area.height)));
    for (int y = area.y; y < area.y + area.height; y += rows) {
      out.push_back(Rect{area.x, y, area.width, std::min(rows, area.y + area.height - y)});
    }
    return out;
  }
  const int columns = static_cast<int>(std::min<size_t>(capacity_bytes * 8 / bits_per_pixel, static_cast<size_t>(area.width)));
  for (int y = area.y; y < area.y + area.height; ++y) {
    for (int x = area.x; x < area.x + area.width; x += columns) {
      out.push_back(Rect{x, y, std::min(columns, area.x + area.width - x), 1});
    }
  }
  return out;
}

size_t blit_data_bytes(const Rect& blit, int bits_per_pixel) {
  return protocol::blit_row_bytes(static_cast<uint32_t>(blit.width), bits_per_pixel) * static_cast<size_t>(blit.height);
}

void pack_blit(const LevelFrame& values, const Rect& blit, int bpp, uint8_t* out) {
  check_depth(bpp);
  const size_t row_bytes = protocol::blit_row_bytes(static_cast<uint32_t>(blit.width), bpp);
  const uint32_t mask = (1u << bpp) - 1u;
  std::fill(out, out + row_bytes * blit.height, uint8_t{0});
  for (int r = 0; r < blit.height; ++r) {
    const uint8_t* src = values.row(blit.y + r) + blit.x;
    uint8_t* dst = out + row_bytes * r;
    if (bpp == 8) {
      std::copy(src, src + blit.width, dst);
      continue;
    }
    for (int i = 0; i < blit.width; ++i) {
      size_t byte;
      int shift;
      locate(i, bpp, byte, shift);
      dst[byte] |= static_cast<uint8_t>((src[i] & mask) << shift);
    }
  }
}

void unpack_blit(const uint8_t* data, const Rect& blit, int bpp, LevelFrame& values) {
  check_depth(bpp);
  const size_t row_bytes = protocol::blit_row_bytes(static_cast<uint32_t>(blit.width), bpp);
  const uint32_t mask = (1u << bpp) - 1u;
  for (int r = 0; r < blit.height; ++r) {
    const uint8_t* src = data + row_bytes * r;
    uint8_t* dst = values.row(blit.y + r) + blit.x;
    if (bpp == 8) {
      std::copy(src, src + blit.width, dst);
      continue;
    }
    for (int i = 0; i < blit.width; ++i) {
      size_t byte;
      int shift;
      locate(i, bpp, byte, shift);
      dst[i] = static_cast<uint8_t>((src[byte] >> shift) & mask);
    }
  }
}

std::vector<uint8_t> build_blit_report(const AuxDisplayLayout& layout, const LevelFrame& values,
                                       const Rect& blit, int bits_per_pixel) {
  const size_t data_bytes = blit_data_bytes(blit, bits_per_pixel);
  if (data_bytes > layout.blit_data_capacity) {
    throw Error(ErrorCode::kInternal, "blit of " + std::to_string(data_bytes) + " bytes exceeds the report's " +
                                          std::to_string(layout.blit_data_capacity));
  }
  std::vector<uint8_t> report(1 + layout.blit_report_bytes, 0);
  report[0] = layout.blit_report_id;
  uint8_t* payload = report.data() + 1;
  const size_t size = layout.blit_report_bytes;
  write_bits(payload, size, layout.x1.bit_offset, layout.x1.bits, static_cast<uint32_t>(blit.x));
  write_bits(payload, size, layout.y1.bit_offset, layout.y1.bits, static_cast<uint32_t>(blit.y));
  write_bits(payload, size, layout.x2.bit_offset, layout.x2.bits, static_cast<uint32_t>(blit.x + blit.width - 1));
  write_bits(payload, size, layout.y2.bit_offset, layout.y2.bits, static_cast<uint32_t>(blit.y + blit.height - 1));
  pack_blit(values, blit, bits_per_pixel, payload + layout.blit_data_offset);
  return report;
}

}  // namespace phosphor::hid
