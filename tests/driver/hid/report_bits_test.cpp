#include "driver/hid/report_bits.h"

#include <gtest/gtest.h>

#include "driver/error.h"

namespace phosphor::hid {
namespace {

TEST(ReportBits, ReadsLittleEndianLsbFirstFields) {
  const uint8_t p[] = {0x34, 0x12, 0xA5};
  EXPECT_EQ(read_bits(p, 3, 0, 16), 0x1234u);
  EXPECT_EQ(read_bits(p, 3, 4, 8), 0x23u);
  EXPECT_EQ(read_bits(p, 3, 16, 1), 1u);
  EXPECT_EQ(read_bits(p, 3, 17, 3), 0b010u);
}

TEST(ReportBits, WriteLeavesNeighboursAlone) {
  uint8_t p[] = {0xFF, 0xFF, 0xFF};
  write_bits(p, 3, 4, 12, 0);
  EXPECT_EQ(p[0], 0x0F);
  EXPECT_EQ(p[1], 0x00);
  EXPECT_EQ(p[2], 0xFF);
  write_bits(p, 3, 4, 12, 0xABC);
  EXPECT_EQ(read_bits(p, 3, 4, 12), 0xABCu);
  EXPECT_EQ(p[0], 0xCF);
}

TEST(ReportBits, ThirtyTwoBitField) {
  uint8_t p[5] = {};
  write_bits(p, 5, 3, 32, 0xDEADBEEF);
  EXPECT_EQ(read_bits(p, 5, 3, 32), 0xDEADBEEFu);
}

TEST(ReportBits, OutOfRangeIsAnInternalError) {
  uint8_t p[2] = {};
  EXPECT_THROW(read_bits(p, 2, 9, 8), Error);
  EXPECT_THROW(write_bits(p, 2, 0, 33, 0), Error);
  EXPECT_THROW(read_bits(p, 2, 0, 0), Error);
}

}  // namespace
}  // namespace phosphor::hid
