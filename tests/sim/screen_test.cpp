#include "sim/screen.h"

#include <gtest/gtest.h>

#include "driver/display_spec.h"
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

TEST(Screen, ReflectiveThemesShowInkAndPaper) {
  for (const char* theme : {"lcd", "epaper"}) {
    const Frame<uint8_t> ink = render_screen(Frame<float>(1, 1, 1, 0.0f), {1, 0, theme});
    const Frame<uint8_t> paper = render_screen(Frame<float>(1, 1, 1, 1.0f), {1, 0, theme});
    EXPECT_GT(ink.at(0, 0, 1), 0) << theme << ": ink is dark grey, not black";
    EXPECT_LT(paper.at(0, 0, 1), 255) << theme << ": paper is not a light source";
    EXPECT_GT(paper.at(0, 0, 1), 150) << theme;
  }
}

TEST(Screen, SpotSigmaDrawsGaussianSpots) {
  Frame<float> l(3, 1, 1, 0.0f);
  l.at(1, 0) = 1.0f;
  ScreenOptions o;
  o.scale = 4;
  o.spot_sigma = 0.5;
  const Frame<uint8_t> s = render_screen(l, o);
  ASSERT_EQ(s.width(), 12);
  EXPECT_GT(s.at(5, 1, 0), s.at(4, 1, 0)) << "brightest near the centre";
  EXPECT_GT(s.at(3, 1, 0), 0) << "light spills into the neighbour";
}

TEST(Screen, UnknownThemeIsAnError) {
  EXPECT_THROW(render_screen(Frame<float>(1, 1, 1), {1, 0, "purple"}), Error);
}

TEST(Screen, EveryThemeADisplaySpecMayNameIsDrawn) {
  for (const std::string& theme : screen_theme_names()) {
    EXPECT_NO_THROW(check_theme(theme)) << theme;
  }
}

}  // namespace
}  // namespace phosphor::sim
