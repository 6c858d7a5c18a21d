#include "driver/level_frame.h"

#include <gtest/gtest.h>

#include "driver/error.h"

namespace phosphor {
namespace {

TEST(Damage, IdenticalFramesHaveNone) {
  LevelFrame a(16, 8, 1, 1);
  EXPECT_FALSE(damage(a, a).has_value());
}

TEST(Damage, BoundsEveryChangedPixel) {
  LevelFrame a(16, 8, 1), b(16, 8, 1);
  b.at(3, 2) = 1;
  b.at(9, 5) = 1;
  const auto r = damage(a, b);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, (Rect{3, 2, 7, 4}));
}

TEST(Damage, DifferentSizesAreWhollyDamaged) {
  EXPECT_EQ(*damage(LevelFrame(2, 2, 1), LevelFrame(4, 3, 1)), (Rect{0, 0, 4, 3}));
}

TEST(Frame, SizeIsBoundedBeforeAllocating) {
  EXPECT_THROW(LevelFrame(0, 4, 1), Error);
  EXPECT_THROW(LevelFrame(kMaxFrameWidth + 1, 1, 1), Error);
  EXPECT_NO_THROW(LevelFrame(1, 1, 1));
}

}  // namespace
}  // namespace phosphor
