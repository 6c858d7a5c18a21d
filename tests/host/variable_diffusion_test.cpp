#include "host/quantize/variable_diffusion.h"

#include <gtest/gtest.h>

namespace phosphor::quantize {
namespace {

TEST(VariableDiffusion, WeightsSumToOneAndAreSymmetricAboutMidGrey) {
  for (VariableDiffusion m : {VariableDiffusion::kOstromoukhov, VariableDiffusion::kZhouFang}) {
    for (int t = 0; t < 256; ++t) {
      const VariableWeights w = variable_weights(m, t);
      EXPECT_NEAR(w.right + w.down_left + w.down, 1.0f, 1e-5f) << t;
      const VariableWeights mirrored = variable_weights(m, 255 - t);
      EXPECT_FLOAT_EQ(w.right, mirrored.right);
    }
  }
  // Ostromoukhov's first entry is {13, 0, 5} / 18; Zhou–Fang's strength peaks at 1.
  EXPECT_FLOAT_EQ(variable_weights(VariableDiffusion::kOstromoukhov, 0).right, 13.0f / 18.0f);
  EXPECT_FLOAT_EQ(zhou_fang_strength(0), 0.0f);
  EXPECT_FLOAT_EQ(zhou_fang_strength(127), 1.0f);
  EXPECT_NEAR(zhou_fang_strength(44), 0.34f, 1e-6f);
}

TEST(VariableDiffusion, FlatFieldsKeepTheirMeanOnAMultilevelTable) {
  const LevelTable t = LevelTable::from_table({0.0, 0.05, 0.3, 1.0});
  for (VariableDiffusion m : {VariableDiffusion::kOstromoukhov, VariableDiffusion::kZhouFang}) {
    for (float v : {0.01f, 0.2f, 0.5f, 0.9f}) {
      const LevelFrame out = variable_diffusion(Frame<float>(64, 512, 1, v), t, m, 5);
      double mean = 0;
      for (uint8_t s : out.samples()) mean += t[s];
      EXPECT_NEAR(mean / out.samples().size(), v, 1.5e-3) << static_cast<int>(m) << " v=" << v;
    }
  }
}

TEST(VariableDiffusion, NoErrorLeavesThroughTheSides) {
  // A 3-pixel-wide strip: every row ends at a side twice. Taps that would leave give
  // their share to the others, so only the last row's error is lost (under one pixel).
  const LevelTable t = LevelTable::linear(2);
  for (VariableDiffusion m : {VariableDiffusion::kOstromoukhov, VariableDiffusion::kZhouFang}) {
    for (float v : {0.03f, 0.3f, 0.5f, 0.77f}) {
      const LevelFrame out = variable_diffusion(Frame<float>(3, 400, 1, v), t, m, 5);
      double sum = 0;
      for (uint8_t s : out.samples()) sum += t[s];
      EXPECT_NEAR(sum, v * 1200.0, 3.0) << static_cast<int>(m) << " v=" << v;
    }
  }
}

}  // namespace
}  // namespace phosphor::quantize
