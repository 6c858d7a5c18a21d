#include "sim/epaper.h"

#include <gtest/gtest.h>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/presets.h"
#include "sim/screen_sequence.h"

namespace phosphor::sim {
namespace {

TEST(Epaper, ARefreshLeavesShareGOfTheOldImage) {
  EpaperPanel panel(Frame<float>(2, 1, 1, 1.0f), 0.08);
  Frame<float> target(2, 1, 1, 0.0f);
  target.at(1, 0) = 1.0f;
  const Frame<float>& r = panel.refresh(target);
  EXPECT_NEAR(r.at(0, 0), 0.08, 1e-6) << "white to black: 8 % ghost";
  EXPECT_NEAR(r.at(1, 0), 1.0, 1e-6) << "unchanged pixel";
  panel.refresh(Frame<float>(2, 1, 1, 0.0f));
  EXPECT_NEAR(panel.reflectance().at(0, 0), 0.08 * 0.08, 1e-6) << "the ghost fades by g each refresh";
  EXPECT_EQ(panel.refreshes(), 2);
  EXPECT_THROW(panel.refresh(Frame<float>(3, 1, 1)), Error);
  EXPECT_THROW(EpaperPanel(Frame<float>(1, 1, 1), 1.0), Error);
}

TEST(Epaper, TheSequenceGhostsThePreviousPlaneThenItsOwnPast) {
  DisplaySpec d = find_display_preset("epd4-800x480");
  d.width = 4;
  d.height = 1;
  d.physics.ghosting = 0.1;
  ScreenSequence seq(d, {}, true);
  LevelFrame black(4, 1, 1, 0), white(4, 1, 1, 3);
  seq.show(encode(d, black));  // previous plane: cleared (white)
  EXPECT_NEAR(seq.light().at(0, 0), 0.1, 1e-6);
  seq.show(encode(d, white, black));
  EXPECT_NEAR(seq.light().at(0, 0), 0.9 + 0.1 * 0.1, 1e-6);
  ScreenSequence off(d, {}, false);
  off.show(encode(d, black));
  EXPECT_EQ(off.light().at(0, 0), 0.0f) << "no physics: the level itself";
}

TEST(ScreenSequenceTest, PersistenceLeavesATrailBehindAMovingDot) {
  DisplaySpec d = find_display_preset("crt32-640x480");
  d.width = 8;
  d.height = 1;
  d.physics.persistence_ms = 30.0;
  d.physics.spot_sigma = 0.0;
  ScreenSequence seq(d, {}, true);
  for (int x = 0; x < 4; ++x) {
    LevelFrame f(8, 1, 1, 0);
    f.at(x, 0) = 31;
    seq.show(encode(d, f));
  }
  const Frame<float>& l = seq.light();
  EXPECT_GT(l.at(3, 0), l.at(2, 0));
  EXPECT_GT(l.at(2, 0), l.at(1, 0));
  EXPECT_GT(l.at(1, 0), l.at(0, 0));
  EXPECT_GT(l.at(0, 0), l.at(7, 0)) << "the oldest position still glows above black";
  EXPECT_EQ(numbered_frame_path("d", "screen", 7), "d/screen-0007.png");
}

}  // namespace
}  // namespace phosphor::sim
