#include "driver/encode.h"

#include <string>

#include "driver/error.h"

namespace phosphor {

int row_pitch(const DisplaySpec& spec) {
  const int packed = (spec.width * spec.layout.bits_per_pixel + 7) / 8;
  return spec.layout.pitch_bytes ? spec.layout.pitch_bytes : packed;
}

size_t framebuffer_size(const DisplaySpec& spec) {
  return static_cast<size_t>(row_pitch(spec)) * spec.height;
}

uint32_t stored_value(const DisplaySpec& spec, int level) {
  if (level < 0 || level >= spec.level_count()) {
    throw Error(ErrorCode::kInternal, "level " + std::to_string(level) + " outside display '" +
                                          spec.name + "' levels");
  }
  return static_cast<uint32_t>(level);
}

int level_of_stored(const DisplaySpec& spec, uint32_t value) {
  if (value >= static_cast<uint32_t>(spec.level_count())) {
    throw Error(ErrorCode::kInvalidInput,
                "stored value " + std::to_string(value) + " is not a level of display '" +
                    spec.name + "' (" + std::to_string(spec.level_count()) + " levels)");
  }
  return static_cast<int>(value);
}

namespace {
// Bit offset of pixel x within its row byte group, honouring the bit order.
inline int bit_shift(int x, int bpp, BitOrder order) {
  const int per_byte = 8 / bpp;
  const int slot = x % per_byte;
  return order == BitOrder::kMsbFirst ? 8 - bpp * (slot + 1) : bpp * slot;
}

void check_size(const DisplaySpec& spec, int width, int height, const char* what) {
  if (width != spec.width || height != spec.height) {
    throw Error(ErrorCode::kInvalidInput,
                std::string(what) + " is " + std::to_string(width) + "x" +
                    std::to_string(height) + " but display '" + spec.name + "' is " +
                    std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
}
}  // namespace

std::vector<uint8_t> encode(const DisplaySpec& spec, const LevelFrame& levels) {
  check_size(spec, levels.width(), levels.height(), "level frame");
  const int bpp = spec.layout.bits_per_pixel;
  const int pitch = row_pitch(spec);
  const uint32_t mask = (1u << bpp) - 1u;
  std::vector<uint8_t> out(framebuffer_size(spec), 0);
  for (int y = 0; y < spec.height; ++y) {
    uint8_t* dst = out.data() + static_cast<size_t>(y) * pitch;
    const uint8_t* src = levels.row(y);
    if (bpp == 8) {
      for (int x = 0; x < spec.width; ++x) dst[x] = static_cast<uint8_t>(stored_value(spec, src[x]));
      continue;
    }
    const int per_byte = 8 / bpp;
    for (int x = 0; x < spec.width; ++x) {
      const uint32_t v = stored_value(spec, src[x]) & mask;
      dst[x / per_byte] |= static_cast<uint8_t>(v << bit_shift(x, bpp, spec.layout.bit_order));
    }
  }
  return out;
}

LevelFrame decode(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer) {
  if (framebuffer.size() != framebuffer_size(spec)) {
    throw Error(ErrorCode::kInvalidInput,
                "framebuffer of " + std::to_string(framebuffer.size()) + " bytes; display '" +
                    spec.name + "' needs " + std::to_string(framebuffer_size(spec)));
  }
  const int bpp = spec.layout.bits_per_pixel;
  const int pitch = row_pitch(spec);
  const int per_byte = 8 / bpp;
  const uint32_t mask = (1u << bpp) - 1u;
  LevelFrame levels(spec.width, spec.height, 1);
  for (int y = 0; y < spec.height; ++y) {
    const uint8_t* src = framebuffer.data() + static_cast<size_t>(y) * pitch;
    uint8_t* dst = levels.row(y);
    for (int x = 0; x < spec.width; ++x) {
      const uint32_t v =
          bpp == 8 ? src[x] : (src[x / per_byte] >> bit_shift(x, bpp, spec.layout.bit_order)) & mask;
      dst[x] = static_cast<uint8_t>(level_of_stored(spec, v));
    }
  }
  return levels;
}

}  // namespace phosphor
