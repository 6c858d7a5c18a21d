// Blits for HID Auxiliary Displays: splitting a damage rectangle into Blit Reports that
// each fit the device's Blit Data capacity, and packing/unpacking the pixels of one blit
// (rows MSB first, each row starting on a byte, see driver/protocol/hid_auxdisplay.h).
// Pure functions: the hidapi transport and the simulated device both use them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "driver/hid/auxdisplay_layout.h"
#include "driver/level_frame.h"

namespace phosphor::hid {

// Splits `area` into rectangles whose Blit Data fits `capacity_bytes`: bands of whole
// rows when a row fits, otherwise one-row segments as wide as fit. Covers `area` exactly,
// without overlap, in row-major order. Empty for an empty area. Throws Error(kInternal)
// for a capacity of 0 or an unsupported depth.
std::vector<Rect> plan_blits(const Rect& area, int bits_per_pixel, size_t capacity_bytes);

// Bytes of Blit Data for a blit of this rectangle.
size_t blit_data_bytes(const Rect& blit, int bits_per_pixel);

// Packs the stored values of `blit` (a rectangle inside `values`) into `out`, which must
// hold blit_data_bytes(). `values` holds one stored value per pixel (< 2^bits_per_pixel).
void pack_blit(const LevelFrame& values, const Rect& blit, int bits_per_pixel, uint8_t* out);
// The inverse: writes the pixels of `blit` into `values` from packed Blit Data.
void unpack_blit(const uint8_t* data, const Rect& blit, int bits_per_pixel, LevelFrame& values);

// One complete Blit Report in hidapi's convention (byte 0 = report ID, 0 when unused),
// padded to the report length: corners X1,Y1,X2,Y2 (inclusive) and the packed data.
std::vector<uint8_t> build_blit_report(const AuxDisplayLayout& layout, const LevelFrame& values,
                                       const Rect& blit, int bits_per_pixel);

}  // namespace phosphor::hid
