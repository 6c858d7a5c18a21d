#include "driver/hid/blit.h"

#include <gtest/gtest.h>

#include <random>

#include "driver/error.h"
#include "tests/driver/hid/descriptors.h"

namespace phosphor::hid {
namespace {

// Every pixel of `area` covered exactly once, every blit inside the capacity.
void expect_exact_cover(const Rect& area, const std::vector<Rect>& blits, int bpp, size_t capacity) {
  LevelFrame hits(area.x + area.width, area.y + area.height, 1);
  for (const Rect& b : blits) {
    EXPECT_LE(blit_data_bytes(b, bpp), capacity);
    ASSERT_GE(b.x, area.x);
    ASSERT_GE(b.y, area.y);
    ASSERT_LE(b.x + b.width, area.x + area.width);
    ASSERT_LE(b.y + b.height, area.y + area.height);
    for (int y = b.y; y < b.y + b.height; ++y)
      for (int x = b.x; x < b.x + b.width; ++x) ++hits.at(x, y);
  }
  for (int y = area.y; y < area.y + area.height; ++y)
    for (int x = area.x; x < area.x + area.width; ++x) ASSERT_EQ(hits.at(x, y), 1) << x << "," << y;
}

TEST(PlanBlits, BandsOfWholeRowsWhenARowFits) {
  // 128x64 at 1 bpp: 16-byte rows; 256 bytes carry 16 rows -> 4 blits (the HUT example).
  const auto blits = plan_blits(Rect{0, 0, 128, 64}, 1, 256);
  ASSERT_EQ(blits.size(), 4u);
  EXPECT_EQ(blits[0], (Rect{0, 0, 128, 16}));
  EXPECT_EQ(blits[3], (Rect{0, 48, 128, 16}));
}

TEST(PlanBlits, LastBandIsShorter) {
  const auto blits = plan_blits(Rect{3, 5, 10, 7}, 8, 30);  // 10-byte rows, 3 rows per blit
  ASSERT_EQ(blits.size(), 3u);
  EXPECT_EQ(blits[2], (Rect{3, 11, 10, 1}));
}

TEST(PlanBlits, WideRowsSplitIntoSegments) {
  // 1024-pixel R8 rows do not fit 256 bytes: four 256-pixel segments per row.
  const auto blits = plan_blits(Rect{0, 0, 1024, 2}, 8, 256);
  ASSERT_EQ(blits.size(), 8u);
  EXPECT_EQ(blits[1], (Rect{256, 0, 256, 1}));
  expect_exact_cover(Rect{0, 0, 1024, 2}, blits, 8, 256);
}

TEST(PlanBlits, ExactCoverForManyShapes) {
  std::mt19937 rng(7);
  for (int i = 0; i < 300; ++i) {
    const int bpp = 1 << (rng() % 4);
    const Rect area{static_cast<int>(rng() % 50), static_cast<int>(rng() % 50), 1 + static_cast<int>(rng() % 300),
                    1 + static_cast<int>(rng() % 40)};
    const size_t capacity = 1 + rng() % 300;
    expect_exact_cover(area, plan_blits(area, bpp, capacity), bpp, capacity);
  }
}

TEST(PlanBlits, EmptyAreaSendsNothing) { EXPECT_TRUE(plan_blits(Rect{0, 0, 0, 10}, 1, 64).empty()); }

TEST(PlanBlits, ZeroCapacityIsABug) { EXPECT_THROW(plan_blits(Rect{0, 0, 1, 1}, 1, 0), Error); }

TEST(PackBlit, OneBitRowsStartOnAByteMsbFirst) {
  LevelFrame f(12, 2, 1);
  f.at(2, 0) = 1;   // blit column 0
  f.at(11, 0) = 1;  // blit column 9 -> second byte, bit 6
  f.at(3, 1) = 1;   // row 1, column 1
  uint8_t out[4];
  pack_blit(f, Rect{2, 0, 10, 2}, 1, out);
  EXPECT_EQ(out[0], 0b10000000);
  EXPECT_EQ(out[1], 0b01000000);
  EXPECT_EQ(out[2], 0b01000000);
  EXPECT_EQ(out[3], 0);
}

TEST(PackBlit, TwoAndFourBitGoldenBytes) {
  LevelFrame f(4, 1, 1);
  f.at(0, 0) = 3;
  f.at(1, 0) = 0;
  f.at(2, 0) = 1;
  f.at(3, 0) = 2;
  uint8_t two[1];
  pack_blit(f, Rect{0, 0, 4, 1}, 2, two);
  EXPECT_EQ(two[0], 0b11000110);
  uint8_t four[2];
  pack_blit(f, Rect{0, 0, 3, 1}, 4, four);
  EXPECT_EQ(four[0], 0x30);
  EXPECT_EQ(four[1], 0x10);
}

TEST(PackBlit, RoundTripAtEveryDepth) {
  std::mt19937 rng(3);
  for (int bpp : {1, 2, 4, 8}) {
    LevelFrame f(37, 9, 1);
    for (auto& v : f.samples()) v = static_cast<uint8_t>(rng() & ((1u << bpp) - 1));
    const Rect r{5, 2, 29, 6};
    std::vector<uint8_t> data(blit_data_bytes(r, bpp));
    pack_blit(f, r, bpp, data.data());
    LevelFrame back(37, 9, 1);
    unpack_blit(data.data(), r, bpp, back);
    for (int y = r.y; y < r.y + r.height; ++y)
      for (int x = r.x; x < r.x + r.width; ++x) ASSERT_EQ(back.at(x, y), f.at(x, y)) << bpp;
  }
}

TEST(BuildBlitReport, HutExampleGoldenBytes) {
  const auto d = testing::hut_bitmapped_display();
  const AuxDisplayLayout layout = find_aux_display_layout(parse(d.data(), d.size()));
  LevelFrame f(128, 64, 1);
  f.at(8, 16) = 1;
  const auto report = build_blit_report(layout, f, Rect{8, 16, 16, 2}, 1);
  ASSERT_EQ(report.size(), 261u);
  EXPECT_EQ(report[0], 2);   // report ID
  EXPECT_EQ(report[1], 8);   // X1
  EXPECT_EQ(report[2], 16);  // Y1
  EXPECT_EQ(report[3], 23);  // X2, inclusive
  EXPECT_EQ(report[4], 17);  // Y2
  EXPECT_EQ(report[5], 0x80);
  for (size_t i = 6; i < report.size(); ++i) ASSERT_EQ(report[i], 0) << i;
}

}  // namespace
}  // namespace phosphor::hid
