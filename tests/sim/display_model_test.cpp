#include "sim/display_model.h"

#include <gtest/gtest.h>

#include "driver/encode.h"
#include "driver/presets.h"

namespace phosphor::sim {
namespace {

TEST(DisplayModel, BilevelFramebufferBitsBecomeLuminance) {
  DisplaySpec d = find_display_preset("bilevel-640x480");
  DisplayModel model(d);
  std::vector<uint8_t> fb(framebuffer_size(d), 0);
  fb[0] = 0b10100000;
  model.load_framebuffer(fb);
  const Frame<float> l = model.relative_luminance();
  EXPECT_EQ(l.at(0, 0), 1.0f);
  EXPECT_EQ(l.at(1, 0), 0.0f);
  EXPECT_EQ(l.at(2, 0), 1.0f);
  EXPECT_EQ(l.at(3, 0), 0.0f);
}

TEST(DisplayModel, RejectsAFramebufferOfTheWrongSize) {
  DisplayModel model(find_display_preset("bilevel-640x480"));
  EXPECT_THROW(model.load_framebuffer(std::vector<uint8_t>(10)), Error);
  EXPECT_EQ(model.framebuffer().size(), framebuffer_size(model.spec())) << "old contents kept";
}

}  // namespace
}  // namespace phosphor::sim
