// The fast path for the commonest job: 8-bit encoded grey in, a bilevel display, packed
// 1-bit rows out (MSB = leftmost pixel, as bilevel framebuffers and PBM store them).
// The linear-light ordered decision "f >= (D + ½)/n²" is moved into the code domain
// once: because decoding is monotonic, each matrix entry becomes the smallest 8-bit code
// that turns its pixel on, and a row of pixels is one vector compare (AVX2 32 pixels per
// instruction, SSE2 16) against a tiled threshold row. Output is bit-identical to
// ordered_dither() on the decoded frame.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "driver/frame.h"
#include "driver/level_table.h"
#include "host/quantize/ordered.h"

namespace phosphor::quantize {

class PackedOrderedDither {
 public:
  // decode[c]: the linear intensity of code c (sRGB-decoded, or c/255 for linear codes).
  // levels must have two entries.
  PackedOrderedDither(const DitherMatrix& matrix, const LevelTable& levels, const std::array<float, 256>& decode);

  // codes: single-channel 8-bit frame; out: height rows of `pitch` >= (width+7)/8 bytes.
  void run(const Frame<uint8_t>& codes, uint8_t* out, size_t pitch) const;

  // Which vector unit run() uses on this CPU: "avx2", "sse2" or "scalar".
  static const char* instruction_set();

 private:
  int n_ = 0;
  std::vector<uint8_t> threshold_;  // threshold_[j·n + i]: smallest code lit at D(i, j)
};

}  // namespace phosphor::quantize
