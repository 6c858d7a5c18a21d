#include "driver/level_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driver/error.h"
#include "driver/presets.h"

namespace phosphor {
namespace {

TEST(LevelTable, LinearBilevelIsZeroAndOne) {
  const LevelTable t = LevelTable::linear(2);
  ASSERT_EQ(t.levels(), 2);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(t[1], 1.0);
}

TEST(LevelTable, LinearFourLevelSpacing) {
  const LevelTable t = LevelTable::linear(4);
  EXPECT_DOUBLE_EQ(t[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(t[2], 2.0 / 3.0);
}

TEST(LevelTable, LogarithmicFollowsTheSeedsRatio) {
  const double i0 = 0.02;
  const int levels = 32;
  const LevelTable t = LevelTable::logarithmic(levels, i0);
  const double r = std::pow(1.0 / i0, 1.0 / (levels - 1));
  EXPECT_DOUBLE_EQ(t[0], i0);
  EXPECT_DOUBLE_EQ(t[levels - 1], 1.0);
  for (int k = 1; k < levels; ++k) EXPECT_NEAR(t[k] / t[k - 1], r, 1e-12) << "k=" << k;
}

TEST(LevelTable, NearestAndFloorLevelInLinearLight) {
  const LevelTable t = LevelTable::linear(4);  // 0, 1/3, 2/3, 1
  EXPECT_EQ(t.floor_level(-0.5), 0);
  EXPECT_EQ(t.floor_level(0.5), 1);
  EXPECT_EQ(t.floor_level(1.0), 3);
  EXPECT_EQ(t.nearest(0.16), 0);
  EXPECT_EQ(t.nearest(0.17), 1);
  EXPECT_EQ(t.nearest(2.0), 3);
}

TEST(LevelTable, RejectsBadParameters) {
  EXPECT_THROW(LevelTable::linear(1), Error);
  EXPECT_THROW(LevelTable::linear(257), Error);
  EXPECT_THROW(LevelTable::logarithmic(8, 0.0), Error);
  EXPECT_THROW(LevelTable::from_table({0.0, 0.5, 0.5}), Error);
  EXPECT_THROW(LevelTable::from_table({0.0, NAN}), Error);
}

TEST(Presets, DefaultIsBilevelAndUnknownNamesAreListed) {
  const DisplaySpec& d = find_display_preset(kDefaultDisplay);
  EXPECT_EQ(d.width, 640);
  EXPECT_EQ(d.height, 480);
  EXPECT_EQ(d.level_count(), 2);
  try {
    find_display_preset("no-such-display");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kNotFound);
    EXPECT_NE(std::string(e.what()).find(kDefaultDisplay), std::string::npos);
  }
}

}  // namespace
}  // namespace phosphor
