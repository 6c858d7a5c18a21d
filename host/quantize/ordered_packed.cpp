#include "host/quantize/ordered_packed.h"

#include <algorithm>
#include <cstring>

#include "driver/error.h"
#include "host/quantize/level_map.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define PHOSPHOR_X86 1
#endif

namespace phosphor::quantize {

PackedOrderedDither::PackedOrderedDither(const DitherMatrix& m, const LevelTable& levels,
                                         const std::array<float, 256>& decode)
    : n_(m.n), threshold_(static_cast<size_t>(m.n) * m.n) {
  if (levels.levels() != 2) {
    throw Error(ErrorCode::kInvalidInput, "packed ordered dither needs a bilevel display, not " +
                                              std::to_string(levels.levels()) + " levels");
  }
  const LevelMap map(levels);
  const double cells = static_cast<double>(m.n) * m.n;
  for (int j = 0; j < m.n; ++j) {
    for (int i = 0; i < m.n; ++i) {
      // The same float arithmetic as ordered_dither(), so both agree on every code.
      const float t = static_cast<float>((m(i, j) + 0.5) / cells);
      int code = 256;
      for (int c = 255; c >= 0; --c) {
        int k;
        float f;
        map.bracket(decode[c], k, f);
        if (f >= t) code = c;
        else break;
      }
      // A code of 256 (never lit) cannot happen: decode[255] saturates to f = 1 > t.
      threshold_[static_cast<size_t>(j) * m.n + i] = static_cast<uint8_t>(std::min(code, 255));
    }
  }
}

namespace {

// Packs one row with plain code: 8 pixels per output byte.
void pack_scalar(const uint8_t* codes, const uint8_t* th, int from, int w, uint8_t* out) {
  for (int x = from; x < w; x += 8) {
    uint8_t byte = 0;
    for (int b = 0; b < 8 && x + b < w; ++b) byte |= static_cast<uint8_t>((codes[x + b] >= th[x + b]) << (7 - b));
    out[x / 8] = byte;
  }
}

#ifdef PHOSPHOR_X86
// movemask puts pixel 0 in bit 0; framebuffers want it in bit 7 of its byte. Reversing
// the bytes of every 8-byte group first (one shuffle) makes movemask's output MSB-first.
__attribute__((target("avx2"))) int pack_avx2(const uint8_t* codes, const uint8_t* th, int w, uint8_t* out) {
  const __m256i reverse8 = _mm256_setr_epi8(7, 6, 5, 4, 3, 2, 1, 0, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3,
                                            2, 1, 0, 15, 14, 13, 12, 11, 10, 9, 8);
  int x = 0;
  for (; x + 32 <= w; x += 32) {
    const __m256i c = _mm256_shuffle_epi8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(codes + x)), reverse8);
    const __m256i t = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(th + x));  // pre-reversed
    const __m256i lit = _mm256_cmpeq_epi8(_mm256_max_epu8(c, t), c);                  // c >= t, unsigned
    const uint32_t bits = static_cast<uint32_t>(_mm256_movemask_epi8(lit));
    std::memcpy(out + x / 8, &bits, 4);
  }
  return x;
}

int pack_sse2(const uint8_t* codes, const uint8_t* th, int w, uint8_t* out) {
  // SSE2 has no byte shuffle: thresholds are reversed in memory, codes by a table on the mask.
  static const auto reverse_bits = [] {
    std::array<uint8_t, 256> r{};
    for (int v = 0; v < 256; ++v) {
      int b = 0;
      for (int i = 0; i < 8; ++i) b |= ((v >> i) & 1) << (7 - i);
      r[v] = static_cast<uint8_t>(b);
    }
    return r;
  }();
  int x = 0;
  for (; x + 16 <= w; x += 16) {
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(codes + x));
    const __m128i t = _mm_loadu_si128(reinterpret_cast<const __m128i*>(th + x));
    const int bits = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(c, t), c));
    out[x / 8] = reverse_bits[bits & 0xff];
    out[x / 8 + 1] = reverse_bits[(bits >> 8) & 0xff];
  }
  return x;
}

bool has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}
#endif

}  // namespace

const char* PackedOrderedDither::instruction_set() {
#ifdef PHOSPHOR_X86
  return has_avx2() ? "avx2" : "sse2";
#else
  return "scalar";
#endif
}

void PackedOrderedDither::run(const Frame<uint8_t>& codes, uint8_t* out, size_t pitch) const {
  const int w = codes.width(), h = codes.height();
  if (codes.channels() != 1) throw Error(ErrorCode::kInvalidInput, "packed ordered dither takes one channel");
  if (pitch < static_cast<size_t>((w + 7) / 8)) {
    throw Error(ErrorCode::kInvalidInput, "packed row pitch " + std::to_string(pitch) + " is below " +
                                              std::to_string((w + 7) / 8) + " bytes");
  }
  // Per matrix row: the thresholds tiled across the width, plus the same row with every
  // 8-byte group reversed for the vector paths.
  const size_t padded = static_cast<size_t>(w) + 32;
  std::vector<uint8_t> plain(static_cast<size_t>(n_) * padded), reversed(static_cast<size_t>(n_) * padded);
  for (int j = 0; j < n_; ++j) {
    for (size_t x = 0; x < padded; ++x) {
      plain[j * padded + x] = threshold_[static_cast<size_t>(j) * n_ + x % n_];
      const size_t group = x / 8 * 8, within = x % 8;
      reversed[j * padded + x] = threshold_[static_cast<size_t>(j) * n_ + (group + 7 - within) % n_];
    }
  }
  for (int y = 0; y < h; ++y) {
    const uint8_t* row = codes.row(y);
    uint8_t* dst = out + static_cast<size_t>(y) * pitch;
    const size_t j = static_cast<size_t>(y % n_);
    int done = 0;
#ifdef PHOSPHOR_X86
    if (has_avx2()) {
      done = pack_avx2(row, reversed.data() + j * padded, w, dst);
    } else {
      // SSE2 reverses bit order on the mask instead, so it compares in plain order.
      done = pack_sse2(row, plain.data() + j * padded, w, dst);
    }
#endif
    pack_scalar(row, plain.data() + j * padded, done, w, dst);
  }
}

}  // namespace phosphor::quantize
