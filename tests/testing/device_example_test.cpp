// The device-level test docs/device-testing.md walks through: a grey ramp is dithered
// for an SSD1306 OLED, encoded into its page layout, sent to the simulated panel, and
// the panel's memory is checked against a reviewed golden file, a CRC and, for a small
// glyph, an ASCII picture.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "driver/encode.h"
#include "driver/presets.h"
#include "host/quantize/quantizer.h"
#include "sim/display_model.h"
#include "testing/framebuffer_matchers.h"

namespace phosphor {
namespace {

using testing::HasCrc32;
using testing::MatchesGolden;
using testing::MatchesPattern;

std::string golden(const std::string& name) {
  const char* root = std::getenv("PHOSPHOR_SOURCE_DIR");
  return std::string(root ? root : ".") + "/tests/testing/golden/" + name;
}

TEST(DeviceExample, RampOnSsd1306MatchesTheGolden) {
  const DisplaySpec& oled = find_display_preset("ssd1306-128x64");
  Frame<float> ramp(oled.width, oled.height, 1);
  for (int y = 0; y < oled.height; ++y)
    for (int x = 0; x < oled.width; ++x) ramp.at(x, y) = static_cast<float>(x) / (oled.width - 1);

  const LevelFrame levels = quantize::find_method("ordered2").run(ramp, oled.levels, {});
  sim::DisplayModel panel(oled);
  panel.load_framebuffer(encode(oled, levels));

  EXPECT_THAT(panel.framebuffer(), MatchesGolden(oled, golden("ssd1306_ramp.pgm")));
  // The same 1024 bytes as a CRC-32 (vkms/IGT style): cheap, golden-file free, and it
  // pins the byte layout too (pages, bit order), not only the pixels.
  EXPECT_THAT(panel.framebuffer(), HasCrc32(0xe15aaf71));
}

TEST(DeviceExample, AGlyphOnATinyPanelMatchesItsPicture) {
  DisplaySpec tiny = find_display_preset("ssd1306-128x64");
  tiny.width = 8;
  tiny.height = 8;
  LevelFrame glyph(8, 8, 1);
  for (int i = 1; i < 7; ++i) {  // a box with a diagonal
    glyph.at(i, 1) = glyph.at(i, 6) = glyph.at(1, i) = glyph.at(6, i) = 1;
    glyph.at(i, i) = 1;
  }
  sim::DisplayModel panel(tiny);
  panel.load_framebuffer(encode(tiny, glyph));
  EXPECT_THAT(panel.framebuffer(), MatchesPattern(tiny, R"(
      ........
      .######.
      .##...#.
      .#.#..#.
      .#..#.#.
      .#...##.
      .######.
      ........
  )"));
}

}  // namespace
}  // namespace phosphor
