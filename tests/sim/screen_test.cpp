#include "sim/screen.h"

#include <gtest/gtest.h>

#include "driver/error.h"

namespace phosphor::sim {
namespace {

TEST(Screen, WhiteThemeEncodesLinearLightAsSrgb) {
  Frame<float> l(3, 1, 1);
  l.samples() = {0.0f, 0.2158605f, 1.0f};
  const Frame<uint8_t> s = render_screen(l, {});
  ASSERT_EQ(s.channels(), 3);
  EXPECT_EQ(s.at(0, 0, 0), 0);
  EXPECT_EQ(s.at(1, 0, 1), 128);  // linear 0.2159 is sRGB code 128
  EXPECT_EQ(s.at(2, 0, 2), 255);
}

TEST(Screen, ScaleAndGapDrawEachPixelAsABlock) {
  Frame<float> l(2, 1, 1, 1.0f);
  const Frame<uint8_t> s = render_screen(l, {3, 1, "white"});
  EXPECT_EQ(s.width(), 6);
  EXPECT_EQ(s.height(), 3);
  EXPECT_EQ(s.at(0, 0, 0), 255);
  EXPECT_EQ(s.at(1, 1, 0), 255);
  EXPECT_EQ(s.at(2, 0, 0), 0) << "gap column";
  EXPECT_EQ(s.at(0, 2, 0), 0) << "gap row";
}

TEST(Screen, GreenPhosphorIsGreen) {
  const Frame<uint8_t> s = render_screen(Frame<float>(1, 1, 1, 1.0f), {1, 0, "green"});
  EXPECT_GT(s.at(0, 0, 1), s.at(0, 0, 0));
  EXPECT_GT(s.at(0, 0, 1), s.at(0, 0, 2));
}

TEST(Screen, UnknownThemeIsAnError) {
  EXPECT_THROW(render_screen(Frame<float>(1, 1, 1), {1, 0, "purple"}), Error);
}

}  // namespace
}  // namespace phosphor::sim
