// Framebuffer layouts: each puts a pixel where its hardware does, and decode(encode(f)) == f
// for every layout, bit order, pitch and storage mode at L in {2, 3, 4, 16, 32, 255, 256}.
#include "driver/layout.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/presets.h"

namespace phosphor {
namespace {

DisplaySpec spec(int w, int h, int levels, int bpp, BitOrder bit_order, MemoryOrder order,
                 int pitch = 0) {
  DisplaySpec d;
  d.name = "test";
  d.width = w;
  d.height = h;
  d.levels = LevelTable::linear(levels);
  d.layout = FramebufferLayout{bpp, bit_order, order, pitch};
  validate(d);
  return d;
}

LevelFrame pattern(int w, int h, int levels, int salt = 0) {
  LevelFrame f(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) f.at(x, y) = static_cast<uint8_t>((x * 7 + y * 13 + salt) % levels);
  return f;
}

TEST(Layout, Ssd1306PagesPutRowYInBitYOfColumnByte) {
  const DisplaySpec& d = find_display_preset("ssd1306-128x64");
  EXPECT_EQ(framebuffer_size(d), 1024u);  // 8 pages x 128 columns
  LevelFrame f(128, 64, 1);
  f.at(5, 10) = 1;   // page 1, bit 2
  f.at(127, 63) = 1; // page 7, bit 7
  const auto fb = encode(d, f);
  EXPECT_EQ(fb[5 + 128 * 1], 1 << 2);
  EXPECT_EQ(fb[127 + 128 * 7], 1 << 7);
  EXPECT_EQ(std::count_if(fb.begin(), fb.end(), [](uint8_t b) { return b != 0; }), 2);
  const PixelLocation loc = locate_pixel(d, 5, 10);
  EXPECT_EQ(loc.byte, 133u);
  EXPECT_EQ(loc.shift, 2);
}

TEST(Layout, VerticalPagesMsbTopAndPageStrideAndPartialLastPage) {
  const DisplaySpec d = spec(3, 10, 2, 1, BitOrder::kMsbFirst, MemoryOrder::kVerticalPages, 4);
  EXPECT_EQ(framebuffer_size(d), 8u);  // 2 pages (10 rows) x 4-byte stride
  LevelFrame f(3, 10, 1);
  f.at(0, 0) = 1;
  f.at(2, 9) = 1;
  const auto fb = encode(d, f);
  EXPECT_EQ(fb[0], 0x80);
  EXPECT_EQ(fb[4 + 2], 0x40);  // row 9 = bit 1 of page 1 counted from the MSB
  EXPECT_EQ(decode(d, fb), f);
}

TEST(Layout, SharpLinesAreAddressedRecordsLsbFirst) {
  const DisplaySpec& d = find_display_preset("sharp-400x240");
  EXPECT_EQ(line_record_bytes(d), 52);  // address + 50 data bytes + dummy
  EXPECT_EQ(framebuffer_size(d), 52u * 240);
  LevelFrame f(400, 240, 1);
  f.at(0, 0) = 1;
  f.at(9, 239) = 1;
  const auto fb = encode(d, f);
  EXPECT_EQ(fb[0], 1) << "line addresses count from 1";
  EXPECT_EQ(fb[1], 0x01) << "LSB first: pixel 0 in bit 0";
  EXPECT_EQ(fb[51], 0) << "dummy byte";
  EXPECT_EQ(fb[52 * 239], 240);
  EXPECT_EQ(fb[52 * 239 + 2], 0x02);
  EXPECT_EQ(decode(d, fb), f);
}

TEST(Layout, LineRecordsMayComeInAnyOrderButEachLineOnce) {
  const DisplaySpec d = spec(16, 3, 2, 1, BitOrder::kLsbFirst, MemoryOrder::kLineAddressed);
  const LevelFrame f = pattern(16, 3, 2);
  auto fb = encode(d, f);
  const int rec = line_record_bytes(d);
  std::swap_ranges(fb.begin(), fb.begin() + rec, fb.begin() + 2 * rec);
  EXPECT_EQ(decode(d, fb), f) << "records carry their line";
  fb[0] = fb[rec];  // two records for one line
  try {
    decode(d, fb);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
  fb[0] = 0;
  EXPECT_THROW(decode(d, fb), Error) << "address 0 names no line";
}

TEST(Layout, TwoPlaneHoldsPreviousThenCurrent) {
  const DisplaySpec& d = find_display_preset("epd4-800x480");
  EXPECT_EQ(plane_size(d), 800u * 480 / 4);
  EXPECT_EQ(framebuffer_size(d), 2 * plane_size(d));
  const LevelFrame cur = pattern(800, 480, 4, 1);
  const LevelFrame prev = pattern(800, 480, 4, 2);
  const auto fb = encode(d, cur, prev);
  EXPECT_EQ(decode(d, fb), cur);
  EXPECT_EQ(decode_plane(d, fb, Plane::kCurrent), cur);
  EXPECT_EQ(decode_plane(d, fb, Plane::kPrevious), prev);
  EXPECT_EQ(locate_pixel(d, 0, 0, Plane::kCurrent).byte, plane_size(d));
  // One image only: the previous plane is the cleared panel, all white.
  const auto single = encode(d, cur);
  EXPECT_EQ(decode_plane(d, single, Plane::kPrevious), LevelFrame(800, 480, 1, 3));
  const DisplaySpec row = spec(8, 1, 2, 1, BitOrder::kMsbFirst, MemoryOrder::kRowMajor);
  EXPECT_THROW(encode(row, LevelFrame(8, 1, 1), LevelFrame(8, 1, 1)), Error);
}

TEST(Layout, WideValuesHonourByteOrder) {
  DisplaySpec d = spec(2, 1, 2, 16, BitOrder::kLsbFirst, MemoryOrder::kRowMajor);
  d.storage = StorageMode::kIntensity;
  d.intensity = {IntensityFormat::kFixedPoint, 16};
  validate(d);
  LevelFrame f(2, 1, 1);
  f.at(1, 0) = 1;
  EXPECT_EQ(encode(d, f), (std::vector<uint8_t>{0, 0, 0xff, 0xff}));
  d.intensity = {IntensityFormat::kFixedPoint, 12};
  validate(d);
  EXPECT_EQ(encode(d, f), (std::vector<uint8_t>{0, 0, 0xff, 0x0f})) << "little-endian 0x0fff";
  d.layout.bit_order = BitOrder::kMsbFirst;
  EXPECT_EQ(encode(d, f), (std::vector<uint8_t>{0, 0, 0x0f, 0xff})) << "big-endian 0x0fff";
}

TEST(Layout, InvalidLayoutsAreRejected) {
  DisplaySpec d;
  d.name = "bad";
  d.width = 8;
  d.height = 300;
  d.levels = LevelTable::linear(2);
  d.layout = {1, BitOrder::kLsbFirst, MemoryOrder::kLineAddressed, 0};
  EXPECT_THROW(validate(d), Error) << "one address byte: <= 255 lines";
  d.height = 8;
  d.layout = {2, BitOrder::kLsbFirst, MemoryOrder::kVerticalPages, 0};
  EXPECT_THROW(validate(d), Error) << "pages are 1 bpp";
  d.layout = {16, BitOrder::kLsbFirst, MemoryOrder::kLineAddressed, 0};
  EXPECT_THROW(validate(d), Error);
  d.layout = {1, BitOrder::kLsbFirst, MemoryOrder::kRowMajor, 0};
  d.width = 16384;
  d.height = 16384;
  d.layout = {32, BitOrder::kLsbFirst, MemoryOrder::kRowMajor, 0};
  d.storage = StorageMode::kIntensity;
  d.intensity.format = IntensityFormat::kFloat32;
  EXPECT_THROW(validate(d), Error) << "1 GiB framebuffer is past the limit";
}

// Every layout x bit order x pitch x storage mode, at L in {2, 3, 4, 16, 32, 255, 256}.
TEST(Layout, EveryLayoutRoundTripsEveryLevelCountAndMode) {
  int cases = 0;
  for (int L : {2, 3, 4, 16, 32, 255, 256}) {
    for (StorageMode mode : {StorageMode::kLevelNumber, StorageMode::kIntensity, StorageMode::kGridVoltage}) {
      DisplaySpec d;
      d.name = "matrix";
      d.width = 37;  // odd: partial bytes at every depth
      d.height = 11; // not a multiple of 8: a partial SSD1306 page
      d.levels = LevelTable::logarithmic(L, 0.01);
      d.storage = mode;
      d.intensity = {IntensityFormat::kFixedPoint, 16};
      d.grid = GridVoltage{2.2, 0.03, 16, 0.0};
      int bpp = 1;
      if (mode == StorageMode::kLevelNumber) {
        while ((1 << bpp) < L) bpp *= 2;
      } else {
        bpp = 16;
        if (L == 2) {  // a bilevel code fits in one bit: 0 and full scale
          d.intensity.bits = 1;
          d.grid.dac_bits = 1;
          d.levels = LevelTable::linear(2);
          bpp = 1;
        }
      }
      for (MemoryOrder order : {MemoryOrder::kRowMajor, MemoryOrder::kVerticalPages,
                                MemoryOrder::kLineAddressed, MemoryOrder::kTwoPlane}) {
        if (order == MemoryOrder::kVerticalPages && bpp != 1) continue;
        if (order == MemoryOrder::kLineAddressed && bpp > 8) continue;
        for (BitOrder bits : {BitOrder::kMsbFirst, BitOrder::kLsbFirst}) {
          for (int extra_pitch : {0, 3}) {
            d.layout = {bpp, bits, order, 0};
            if (extra_pitch) d.layout.pitch_bytes = row_pitch(d) + extra_pitch;
            validate(d);
            const LevelFrame cur = pattern(d.width, d.height, L, 0);
            const LevelFrame prev = pattern(d.width, d.height, L, 5);
            const auto fb = order == MemoryOrder::kTwoPlane ? encode(d, cur, prev) : encode(d, cur);
            ASSERT_EQ(fb.size(), framebuffer_size(d));
            ASSERT_EQ(decode(d, fb), cur) << "L=" << L << " " << to_string(mode) << " "
                                          << to_string(order) << " " << to_string(bits)
                                          << " pitch+" << extra_pitch;
            if (order == MemoryOrder::kTwoPlane) {
              ASSERT_EQ(decode_plane(d, fb, Plane::kPrevious), prev);
            }
            for (int y = 0; y < d.height; y += 3) {
              for (int x = 0; x < d.width; x += 5) {
                ASSERT_EQ(read_stored(d, fb, x, y), stored_value(d, cur.at(x, y)));
              }
            }
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_GE(cases, 100);
}

TEST(Layout, EncodeRejectsALevelPastTheTable) {
  const DisplaySpec d = spec(4, 1, 3, 2, BitOrder::kMsbFirst, MemoryOrder::kRowMajor);
  LevelFrame f(4, 1, 1);
  f.at(2, 0) = 3;
  EXPECT_THROW(encode(d, f), Error);
}

}  // namespace
}  // namespace phosphor
