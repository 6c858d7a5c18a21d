// Reading and writing one value inside a HID report payload. HID packs fields least
// significant bit first, little-endian, at arbitrary bit offsets (HID 1.11 §5.8).
#pragma once

#include <cstddef>
#include <cstdint>

namespace phosphor::hid {

// The `bits`-wide (1..32) value at `bit_offset` of a `size`-byte payload. Throws
// Error(kInternal) if the field does not lie inside the payload (a caller bug: layouts
// are validated against the descriptor before use).
uint32_t read_bits(const uint8_t* payload, size_t size, uint32_t bit_offset, uint32_t bits);
// Stores the low `bits` bits of `value` at `bit_offset`, leaving other bits alone.
void write_bits(uint8_t* payload, size_t size, uint32_t bit_offset, uint32_t bits, uint32_t value);

}  // namespace phosphor::hid
