#include "driver/encode.h"

#include <algorithm>
#include <string>

#include "driver/error.h"

namespace phosphor {

uint32_t stored_value(const DisplaySpec& spec, int level) {
  if (level < 0 || level >= spec.level_count()) {
    throw Error(ErrorCode::kInternal, "level " + std::to_string(level) + " outside display '" +
                                          spec.name + "' levels");
  }
  return stored_code(spec, level);
}

namespace {

[[noreturn]] void not_a_level(const DisplaySpec& spec, uint32_t value) {
  throw Error(ErrorCode::kInvalidInput,
              "stored value " + std::to_string(value) + " is not a level of display '" +
                  spec.name + "' (" + std::to_string(spec.level_count()) + " levels, " +
                  to_string(spec.storage) + " storage)");
}

// Maps stored codes back to levels: a direct table for codes up to 16 bits, a binary
// search over the (strictly increasing) codes for 32-bit ones.
class CodeIndex {
 public:
  explicit CodeIndex(const DisplaySpec& spec) : spec_(spec), codes_(stored_values(spec)) {
    const int bits = spec.layout.bits_per_pixel;
    if (bits <= 16) {
      table_.assign(size_t{1} << bits, -1);
      for (size_t k = 0; k < codes_.size(); ++k) table_[codes_[k]] = static_cast<int16_t>(k);
    }
  }
  uint32_t code(int level) const { return codes_[level]; }
  int level(uint32_t value) const {
    if (!table_.empty()) {
      const int k = value < table_.size() ? table_[value] : -1;
      if (k < 0) not_a_level(spec_, value);
      return k;
    }
    auto it = std::lower_bound(codes_.begin(), codes_.end(), value);
    if (it == codes_.end() || *it != value) not_a_level(spec_, value);
    return static_cast<int>(it - codes_.begin());
  }

 private:
  const DisplaySpec& spec_;
  std::vector<uint32_t> codes_;
  std::vector<int16_t> table_;
};

void check_size(const DisplaySpec& spec, int width, int height, const char* what) {
  if (width != spec.width || height != spec.height) {
    throw Error(ErrorCode::kInvalidInput,
                std::string(what) + " is " + std::to_string(width) + "x" +
                    std::to_string(height) + " but display '" + spec.name + "' is " +
                    std::to_string(spec.width) + "x" + std::to_string(spec.height));
  }
}

void put(const DisplaySpec& spec, uint8_t* fb, const PixelLocation& loc, uint32_t v) {
  if (loc.bits < 8) {
    fb[loc.byte] |= static_cast<uint8_t>(v << loc.shift);
    return;
  }
  const int n = loc.bits / 8;
  const bool big = spec.layout.bit_order == BitOrder::kMsbFirst;
  for (int i = 0; i < n; ++i) {
    const int byte_of_value = big ? n - 1 - i : i;  // 0 = least significant
    fb[loc.byte + i] = static_cast<uint8_t>(v >> (8 * byte_of_value));
  }
}

uint32_t get(const DisplaySpec& spec, const uint8_t* fb, const PixelLocation& loc) {
  if (loc.bits < 8) return (fb[loc.byte] >> loc.shift) & ((1u << loc.bits) - 1u);
  const int n = loc.bits / 8;
  const bool big = spec.layout.bit_order == BitOrder::kMsbFirst;
  uint32_t v = 0;
  for (int i = 0; i < n; ++i) {
    const int byte_of_value = big ? n - 1 - i : i;
    v |= static_cast<uint32_t>(fb[loc.byte + i]) << (8 * byte_of_value);
  }
  return v;
}

void write_plane(const DisplaySpec& spec, const CodeIndex& index, const LevelFrame& levels,
                 Plane plane, uint8_t* out) {
  for (int y = 0; y < spec.height; ++y) {
    const uint8_t* src = levels.row(y);
    for (int x = 0; x < spec.width; ++x) {
      if (src[x] >= spec.level_count()) {
        throw Error(ErrorCode::kInvalidInput,
                    "level frame pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                        ") holds level " + std::to_string(src[x]) + " but display '" + spec.name +
                        "' has levels 0.." + std::to_string(spec.level_count() - 1));
      }
      put(spec, out, locate_pixel(spec, x, y, plane), index.code(src[x]));
    }
  }
}

// A colour display: each pixel's components' level numbers, packed into their bit fields.
void write_colour(const DisplaySpec& spec, const LevelFrame& levels, uint8_t* out) {
  const int channels = spec.channels();
  if (levels.channels() != channels) {
    throw Error(ErrorCode::kInvalidInput, "level frame has " + std::to_string(levels.channels()) +
                                              " channel(s) but colour display '" + spec.name + "' needs " +
                                              std::to_string(channels) + " (r, g, b)");
  }
  for (int y = 0; y < spec.height; ++y) {
    const uint8_t* src = levels.row(y);
    for (int x = 0; x < spec.width; ++x) {
      uint32_t v = 0;
      for (int c = 0; c < channels; ++c) {
        const ColourComponent& k = spec.components[c];
        const int level = src[x * channels + c];
        if (level >= k.levels.levels()) {
          throw Error(ErrorCode::kInvalidInput,
                      "level frame pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") holds " +
                          k.name + " level " + std::to_string(level) + " but display '" + spec.name + "' has " +
                          k.name + " levels 0.." + std::to_string(k.levels.levels() - 1));
        }
        v |= static_cast<uint32_t>(level) << k.shift;
      }
      put(spec, out, locate_pixel(spec, x, y), v);
    }
  }
}

LevelFrame read_colour(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer) {
  const int channels = spec.channels();
  LevelFrame levels(spec.width, spec.height, channels);
  for (int y = 0; y < spec.height; ++y) {
    uint8_t* dst = levels.row(y);
    for (int x = 0; x < spec.width; ++x) {
      const uint32_t v = get(spec, framebuffer.data(), locate_pixel(spec, x, y));
      for (int c = 0; c < channels; ++c) {
        const ColourComponent& k = spec.components[c];
        const uint32_t level = (v >> k.shift) & ((1u << k.bits) - 1u);
        if (level >= static_cast<uint32_t>(k.levels.levels())) {
          throw Error(ErrorCode::kInvalidInput,
                      "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") of display '" + spec.name +
                          "' stores " + k.name + " code " + std::to_string(level) + ", past its " +
                          std::to_string(k.levels.levels()) + " levels");
        }
        dst[x * channels + c] = static_cast<uint8_t>(level);
      }
    }
  }
  return levels;
}

std::vector<uint8_t> encode_impl(const DisplaySpec& spec, const LevelFrame& current,
                                 const LevelFrame* previous) {
  check_size(spec, current.width(), current.height(), "level frame");
  if (spec.is_colour()) {
    std::vector<uint8_t> out(framebuffer_size(spec), 0);
    write_colour(spec, current, out.data());
    return out;
  }
  if (current.channels() != 1) {
    throw Error(ErrorCode::kInvalidInput, "level frame has " + std::to_string(current.channels()) +
                                              " channels but display '" + spec.name +
                                              "' is monochrome; quantize to one channel");
  }
  const CodeIndex index(spec);
  std::vector<uint8_t> out(framebuffer_size(spec), 0);
  write_plane(spec, index, current, Plane::kCurrent, out.data());
  if (spec.layout.order == MemoryOrder::kTwoPlane) {
    if (previous) {
      check_size(spec, previous->width(), previous->height(), "previous level frame");
      write_plane(spec, index, *previous, Plane::kPrevious, out.data());
    } else {
      const LevelFrame cleared(spec.width, spec.height, 1,
                               static_cast<uint8_t>(spec.level_count() - 1));
      write_plane(spec, index, cleared, Plane::kPrevious, out.data());
    }
  }
  if (spec.layout.order == MemoryOrder::kLineAddressed) {
    const int record = line_record_bytes(spec);
    for (int y = 0; y < spec.height; ++y) out[static_cast<size_t>(y) * record] = static_cast<uint8_t>(y + 1);
  }
  return out;
}

void check_framebuffer(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer) {
  if (framebuffer.size() != framebuffer_size(spec)) {
    throw Error(ErrorCode::kInvalidInput,
                "framebuffer of " + std::to_string(framebuffer.size()) + " bytes; display '" +
                    spec.name + "' needs " + std::to_string(framebuffer_size(spec)));
  }
}

}  // namespace

int level_of_stored(const DisplaySpec& spec, uint32_t value) {
  if (spec.storage == StorageMode::kLevelNumber) {
    if (value >= static_cast<uint32_t>(spec.level_count())) not_a_level(spec, value);
    return static_cast<int>(value);
  }
  const std::vector<uint32_t> codes = stored_values(spec);
  auto it = std::lower_bound(codes.begin(), codes.end(), value);
  if (it == codes.end() || *it != value) not_a_level(spec, value);
  return static_cast<int>(it - codes.begin());
}

std::vector<uint8_t> encode(const DisplaySpec& spec, const LevelFrame& levels) {
  return encode_impl(spec, levels, nullptr);
}

std::vector<uint8_t> encode(const DisplaySpec& spec, const LevelFrame& current,
                            const LevelFrame& previous) {
  if (spec.layout.order != MemoryOrder::kTwoPlane) {
    throw Error(ErrorCode::kInvalidInput, "display '" + spec.name + "' has a " +
                                              to_string(spec.layout.order) +
                                              " framebuffer with one plane; pass one level frame");
  }
  return encode_impl(spec, current, &previous);
}

uint32_t read_stored(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer, int x, int y,
                     Plane plane) {
  check_framebuffer(spec, framebuffer);
  if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) {
    throw Error(ErrorCode::kInvalidInput, "pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                              ") is outside display '" + spec.name + "'");
  }
  return get(spec, framebuffer.data(), locate_pixel(spec, x, y, plane));
}

LevelFrame decode_plane(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer,
                        Plane plane) {
  check_framebuffer(spec, framebuffer);
  if (spec.is_colour()) return read_colour(spec, framebuffer);
  if (spec.layout.order != MemoryOrder::kTwoPlane) plane = Plane::kCurrent;
  const CodeIndex index(spec);
  LevelFrame levels(spec.width, spec.height, 1);
  // Line records may arrive in any order; each names its line. Map record -> line.
  std::vector<int> line_of_record(spec.height);
  for (int r = 0; r < spec.height; ++r) line_of_record[r] = r;
  if (spec.layout.order == MemoryOrder::kLineAddressed) {
    std::vector<bool> seen(spec.height, false);
    const int record = line_record_bytes(spec);
    for (int r = 0; r < spec.height; ++r) {
      const int address = framebuffer[static_cast<size_t>(r) * record];
      if (address < 1 || address > spec.height || seen[address - 1]) {
        throw Error(ErrorCode::kInvalidInput,
                    "line record " + std::to_string(r) + " of display '" + spec.name +
                        "' has line address " + std::to_string(address) +
                        (address >= 1 && address <= spec.height ? " twice" : "") +
                        "; addresses must name each line 1.." + std::to_string(spec.height) +
                        " once");
      }
      seen[address - 1] = true;
      line_of_record[r] = address - 1;
    }
  }
  for (int r = 0; r < spec.height; ++r) {
    uint8_t* dst = levels.row(line_of_record[r]);
    for (int x = 0; x < spec.width; ++x) {
      dst[x] = static_cast<uint8_t>(
          index.level(get(spec, framebuffer.data(), locate_pixel(spec, x, r, plane))));
    }
  }
  return levels;
}

LevelFrame decode(const DisplaySpec& spec, const std::vector<uint8_t>& framebuffer) {
  return decode_plane(spec, framebuffer, Plane::kCurrent);
}

}  // namespace phosphor
