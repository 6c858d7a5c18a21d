#include "host/quantize/ordered_packed.h"

#include <gtest/gtest.h>

#include <cmath>

#include "host/quantize/blue_noise.h"
#include "io/srgb.h"

namespace phosphor::quantize {
namespace {

std::array<float, 256> srgb_table() {
  std::array<float, 256> t{};
  for (int c = 0; c < 256; ++c) t[c] = static_cast<float>(srgb_to_linear(c / 255.0));
  return t;
}

TEST(OrderedPacked, BitIdenticalToTheFloatPathForEveryCodeAndWidth) {
  const auto decode = srgb_table();
  for (const DitherMatrix& m : {seed_matrix_2x2(), bayer_matrix(8), blue_noise_64(), clustered_dot_matrix(6)}) {
    for (int w : {1, 7, 16, 33, 100, 301}) {
      const int h = 70;
      Frame<uint8_t> codes(w, h, 1);
      Frame<float> linear(w, h, 1);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          codes.at(x, y) = static_cast<uint8_t>((x * 37 + y * 11 + x * y) % 256);
          linear.at(x, y) = decode[codes.at(x, y)];
        }
      }
      for (const LevelTable& t : {LevelTable::linear(2), LevelTable::linear(2, 0.05)}) {
        const LevelFrame expected = ordered_dither(linear, t, m);
        const size_t pitch = (w + 7) / 8 + 3;
        std::vector<uint8_t> packed(pitch * h, 0xAA);
        PackedOrderedDither(m, t, decode).run(codes, packed.data(), pitch);
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            const int bit = (packed[y * pitch + x / 8] >> (7 - x % 8)) & 1;
            ASSERT_EQ(bit, expected.at(x, y)) << "n=" << m.n << " w=" << w << " at " << x << "," << y << " via "
                                              << PackedOrderedDither::instruction_set();
          }
        }
      }
    }
  }
  EXPECT_THROW(PackedOrderedDither(bayer_matrix(8), LevelTable::linear(4), decode), Error);
}

}  // namespace
}  // namespace phosphor::quantize
