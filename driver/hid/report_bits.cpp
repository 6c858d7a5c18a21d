#include "driver/hid/report_bits.h"

#include <string>

#include "driver/error.h"

namespace phosphor::hid {
namespace {
void check_span(size_t size, uint32_t bit_offset, uint32_t bits) {
  if (bits == 0 || bits > 32 || static_cast<uint64_t>(bit_offset) + bits > static_cast<uint64_t>(size) * 8) {
    throw Error(ErrorCode::kInternal, "HID field of " + std::to_string(bits) + " bits at bit " +
                                          std::to_string(bit_offset) + " does not fit a " +
                                          std::to_string(size) + "-byte report");
  }
}
}  // namespace

uint32_t read_bits(const uint8_t* payload, size_t size, uint32_t bit_offset, uint32_t bits) {
  check_span(size, bit_offset, bits);
  uint64_t value = 0;
  for (uint32_t i = 0; i < bits; ++i) {
    const uint32_t bit = bit_offset + i;
    value |= static_cast<uint64_t>((payload[bit / 8] >> (bit % 8)) & 1u) << i;
  }
  return static_cast<uint32_t>(value);
}

void write_bits(uint8_t* payload, size_t size, uint32_t bit_offset, uint32_t bits, uint32_t value) {
  check_span(size, bit_offset, bits);
  for (uint32_t i = 0; i < bits; ++i) {
    const uint32_t bit = bit_offset + i;
    const uint8_t mask = static_cast<uint8_t>(1u << (bit % 8));
    if ((value >> i) & 1u) {
      payload[bit / 8] |= mask;
    } else {
      payload[bit / 8] &= static_cast<uint8_t>(~mask);
    }
  }
}

}  // namespace phosphor::hid
