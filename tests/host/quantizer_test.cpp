// Properties every registered method must have, checked over the whole registry.
#include "host/quantize/quantizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "driver/error.h"

namespace phosphor::quantize {
namespace {

Frame<float> ramp(int w, int h) {
  Frame<float> f(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f.at(x, y) = static_cast<float>(x) / (w - 1) * (0.6f + 0.4f * y / (h - 1));
  }
  return f;
}

double displayed_mean(const LevelFrame& f, const LevelTable& t) {
  double sum = 0;
  for (uint8_t s : f.samples()) sum += t[s];
  return sum / static_cast<double>(f.samples().size());
}

TEST(Registry, HasEveryMethodTheIssueNames) {
  for (const char* name : {"threshold", "random", "ordered2", "bayer8", "cell2", "cell3", "cell4",
                           "cell4-random", "fs", "jjn", "stucki", "atkinson", "burkes", "sierra3",
                           "sierra2", "sierra-lite", "fs-serpentine", "bayer64", "clustered8",
                           "cell4-expand", "cell8-clustered"}) {
    EXPECT_EQ(find_method(name).name, name);
  }
  std::set<std::string> names;
  for (const auto& m : methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << "duplicate " << m.name;
    EXPECT_FALSE(m.description.empty()) << m.name;
    EXPECT_FALSE(m.family.empty()) << m.name;
    EXPECT_GE(m.expand, 1);
  }
  EXPECT_THROW(find_method("nope"), Error);
}

TEST(Registry, EveryMethodGivesValidLevelsOfTheRightSizeOnEveryKindOfTable) {
  const Frame<float> image = ramp(37, 21);
  const LevelTable tables[] = {LevelTable::linear(2), LevelTable::from_table({0.0, 0.08, 0.3, 1.0}),
                               LevelTable::logarithmic(32, 0.01), LevelTable::linear(256)};
  for (const auto& m : methods()) {
    for (const LevelTable& t : tables) {
      const LevelFrame out = m.run(image, t, Options{});
      ASSERT_EQ(out.width(), image.width() * m.expand) << m.name;
      ASSERT_EQ(out.height(), image.height() * m.expand) << m.name;
      ASSERT_EQ(out.channels(), 1);
      for (uint8_t s : out.samples()) ASSERT_LT(s, t.levels()) << m.name;
    }
  }
}

TEST(Registry, DitheringMethodsKeepTheMeanInLinearLight) {
  // A flat field between two levels of a non-uniform table: every method but plain
  // thresholding must show the same mean intensity in linear light. The field is tall
  // and narrow because error diffusion's only loss is the error still owed by the last
  // rows, at most half a level step per column, i.e. step/(2·rows) of the mean.
  const LevelTable t = LevelTable::from_table({0.0, 0.07, 0.4, 1.0});
  for (const auto& m : methods()) {
    if (m.family == "threshold" || m.name.rfind("atkinson", 0) == 0) continue;
    for (float v : {0.03f, 0.21f, 0.62f}) {
      const double gap = v < 0.07f ? 0.07 : v < 0.4f ? 0.33 : 0.6;
      const LevelFrame out = m.run(Frame<float>(32 / m.expand, 1024 / m.expand, 1, v), t, Options{});
      // Error diffusion: the end-of-image loss. Cells and ordered matrices show n²
      // means between two levels: within half of one of those steps (n >= 2).
      double tolerance = gap / 1024 + 1e-4;
      if (m.family == "cell" || m.family == "ordered") tolerance = 0.5 * gap / 4;
      // DBS minimises perceived error, not the mean; on this 32-pixel-wide strip the
      // zero-error margin beside the image lets it drift by about a thousandth.
      if (m.family == "dbs") tolerance = 2e-3;
      if (m.family == "random") tolerance = 4 * gap * 0.5 / std::sqrt(32.0 * 1024.0);  // 4 sigma
      EXPECT_NEAR(displayed_mean(out, t), v, tolerance) << m.name << " v=" << v;
    }
  }
}

TEST(Registry, OutputDependsOnlyOnTheSeedNeverOnThreads) {
  const Frame<float> image = ramp(70, 40);
  const LevelTable t = LevelTable::from_table({0.0, 0.2, 0.5, 1.0});
  for (const auto& m : methods()) {
    Options one;
    one.seed = 42;
    const LevelFrame a = m.run(image, t, one);
    Options many = one;
    many.threads = 3;
    EXPECT_EQ(m.run(image, t, many), a) << m.name;
    if (m.seeded) {
      Options other = one;
      other.seed = 43;
      EXPECT_NE(m.run(image, t, other), a) << m.name << " ignores its seed";
    }
  }
}

TEST(Registry, SaturatedBlackAndWhiteStayExact) {
  // Bands far below black, far above white, far below black again: every output pixel
  // must be exactly the darkest or brightest level right up to each edge — no error
  // from the saturated input leaks across. 2520 = lcm(1..8), so cell blocks and
  // expanded cells never straddle a band edge.
  const LevelTable t = LevelTable::from_table({0.01, 0.3, 1.0});
  auto band = [](int x, int width) { return x * 3 / width == 1; };  // the middle third is white
  for (const auto& m : methods()) {
    const int w = 2520 / m.expand, h = 16 / (m.expand > 4 ? 2 : 1);
    Frame<float> f(w, h, 1);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) f.at(x, y) = band(x, w) ? 3.0f : -1.0f;
    }
    const LevelFrame out = m.run(f, t, Options{});
    for (int y = 0; y < out.height(); ++y) {
      for (int x = 0; x < out.width(); ++x) {
        ASSERT_EQ(out.at(x, y), band(x, out.width()) ? 2 : 0) << m.name << " at " << x << "," << y;
      }
    }
  }
}

TEST(Quantizer, ColourQuantizesOneComponentPerChannel) {
  Frame<float> rgb(32, 16, 3);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 32; ++x) {
      rgb.at(x, y, 0) = 0.25f;
      rgb.at(x, y, 1) = x / 31.0f;
      rgb.at(x, y, 2) = 1.0f;
    }
  }
  const LevelTable t = LevelTable::linear(4);
  const Method& fs = find_method("fs");
  const LevelFrame out = quantize_channels(fs, rgb, t, Options{});
  ASSERT_EQ(out.channels(), 3);
  Frame<float> green(32, 16, 1);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 32; ++x) green.at(x, y) = rgb.at(x, y, 1);
  }
  const LevelFrame g = fs.run(green, t, Options{});
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 32; ++x) {
      EXPECT_EQ(out.at(x, y, 1), g.at(x, y));
      EXPECT_EQ(out.at(x, y, 2), 3);
    }
  }
  rgb.at(3, 2, 2) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(quantize_channels(fs, rgb, t, Options{}), Error);
}

}  // namespace
}  // namespace phosphor::quantize
