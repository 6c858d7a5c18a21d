#include "driver/presets.h"

#include <gtest/gtest.h>

#include <cmath>

#include "driver/encode.h"
#include "driver/error.h"

namespace phosphor {
namespace {

TEST(Presets, TheIssueListIsThereAndTheDefaultIsBilevel) {
  for (const char* name : {"bilevel-640x480", "ssd1306-128x64", "sharp-400x240", "epd4-800x480",
                           "crt32-640x480", "crt256-1024x768"}) {
    EXPECT_NO_THROW(validate(find_display_preset(name))) << name;
  }
  EXPECT_EQ(std::string(kDefaultDisplay), "bilevel-640x480");
  EXPECT_EQ(find_display_preset(kDefaultDisplay).level_count(), 2);
  EXPECT_THROW(find_display_preset("nope"), Error);
}

TEST(Presets, ParametersAreTheOnesTheyClaim) {
  const DisplaySpec& crt32 = find_display_preset("crt32-640x480");
  EXPECT_EQ(crt32.level_count(), 32);
  EXPECT_EQ(crt32.storage, StorageMode::kGridVoltage);
  EXPECT_EQ(crt32.levels.spacing(), LevelSpacing::kLogarithmic);
  EXPECT_NEAR(crt32.levels[1] / crt32.levels[0], 1.1345, 1e-4);  // r = (1/0.02)^(1/31)

  const DisplaySpec& crt256 = find_display_preset("crt256-1024x768");
  EXPECT_EQ(crt256.level_count(), 256);
  EXPECT_DOUBLE_EQ(crt256.grid.gamma, 2.5);
  EXPECT_NEAR(crt256.levels[1] / crt256.levels[0], 1.01822, 1e-5);  // r = 100^(1/255)
  const auto codes = stored_values(crt256);
  EXPECT_EQ(codes.back(), 4095u) << "full scale of a 12-bit DAC";

  EXPECT_EQ(find_display_preset("epd4-800x480").level_count(), 4);
  EXPECT_EQ(find_display_preset("epd4-800x480").layout.order, MemoryOrder::kTwoPlane);
  EXPECT_EQ(find_display_preset("sharp-400x240").layout.order, MemoryOrder::kLineAddressed);
  EXPECT_EQ(find_display_preset("ssd1306-128x64").layout.order, MemoryOrder::kVerticalPages);
}

TEST(Presets, EveryPresetRoundTripsAllItsLevels) {
  for (const DisplaySpec& d : display_presets()) {
    LevelFrame f(d.width, d.height, d.channels());
    for (int y = 0; y < d.height; ++y)
      for (int x = 0; x < d.width; ++x)
        for (int c = 0; c < d.channels(); ++c)
          f.at(x, y, c) = static_cast<uint8_t>((x + 3 * y + 7 * c) % d.channel_levels(c).levels());
    EXPECT_EQ(decode(d, encode(d, f)), f) << d.name;
  }
}

}  // namespace
}  // namespace phosphor
