#include "host/quantize/cells.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "driver/error.h"

namespace phosphor::quantize {
namespace {

// The seed's table for a 2×2 cell on a four-level display, entries 0..12, each written
// as its rows: {top-left, top-right, bottom-left, bottom-right}.
constexpr int kSeedTable[13][4] = {
    {0, 0, 0, 0}, {0, 1, 0, 0}, {0, 1, 1, 0}, {1, 1, 1, 0}, {1, 1, 1, 1}, {1, 2, 1, 1}, {1, 2, 2, 1},
    {2, 2, 2, 1}, {2, 2, 2, 2}, {2, 3, 2, 2}, {2, 3, 3, 2}, {3, 3, 3, 2}, {3, 3, 3, 3},
};

// The cell-average intensity of seed entry q on a linear four-level display.
float seed_entry_intensity(int q) { return static_cast<float>(q) / 12.0f; }

TEST(Cells, TwoByTwoOnFourLevelsHasThirteenLevels) {
  EXPECT_EQ(cell_levels(2, 4), 13);
  EXPECT_EQ(cell_levels(2, 2), 5);
  EXPECT_EQ(cell_levels(3, 4), 28);
  EXPECT_EQ(cell_levels(4, 2), 17);
}

TEST(Cells, BlockModeReproducesEverySeedTableEntry) {
  const LevelTable four = LevelTable::linear(4);
  CellOptions o;
  o.n = 2;
  for (int q = 0; q <= 12; ++q) {
    const LevelFrame f = halftone_cells(Frame<float>(2, 2, 1, seed_entry_intensity(q)), four, o);
    EXPECT_EQ(f.at(0, 0), kSeedTable[q][0]) << "entry " << q << " top-left";
    EXPECT_EQ(f.at(1, 0), kSeedTable[q][1]) << "entry " << q << " top-right";
    EXPECT_EQ(f.at(0, 1), kSeedTable[q][2]) << "entry " << q << " bottom-left";
    EXPECT_EQ(f.at(1, 1), kSeedTable[q][3]) << "entry " << q << " bottom-right";
  }
}

TEST(Cells, ExpandModeTurnsEachScenePixelIntoASeedCell) {
  const LevelTable four = LevelTable::linear(4);
  Frame<float> scene(13, 1, 1);
  for (int q = 0; q <= 12; ++q) scene.at(q, 0) = seed_entry_intensity(q);
  CellOptions o;
  o.n = 2;
  o.mode = CellMode::kExpand;
  const LevelFrame f = halftone_cells(scene, four, o);
  ASSERT_EQ(f.width(), 26);
  ASSERT_EQ(f.height(), 2);
  for (int q = 0; q <= 12; ++q) {
    EXPECT_EQ(f.at(2 * q, 0), kSeedTable[q][0]) << q;
    EXPECT_EQ(f.at(2 * q + 1, 0), kSeedTable[q][1]) << q;
    EXPECT_EQ(f.at(2 * q, 1), kSeedTable[q][2]) << q;
    EXPECT_EQ(f.at(2 * q + 1, 1), kSeedTable[q][3]) << q;
  }
}

TEST(Cells, CellValueIsNearestInLinearLightOnANonUniformTable) {
  const LevelTable t = LevelTable::from_table({0.0, 0.1, 0.4, 1.0});
  // Between I_1 = 0.1 and I_2 = 0.4 a 2×2 cell has steps of 0.075.
  EXPECT_EQ(cell_value(0.1f, 2, t), 4);
  EXPECT_EQ(cell_value(0.17f, 2, t), 5);   // 0.175 is nearest
  EXPECT_EQ(cell_value(0.4f, 2, t), 8);
  EXPECT_EQ(cell_value(2.0f, 2, t), 12);   // saturated
  EXPECT_EQ(cell_value(-1.0f, 2, t), 0);
}

// Nested ("successively higher grid patterns with the same pixels set"): going from q to
// q+1 raises exactly one pixel by one level and lowers none.
void expect_nested(int n, CellOrder order, int levels) {
  const LevelTable table = LevelTable::linear(levels);
  CellOptions o;
  o.n = n;
  o.order = order;
  o.mode = CellMode::kExpand;
  const int count = cell_levels(n, levels);
  Frame<float> scene(count, 1, 1);
  for (int q = 0; q < count; ++q) scene.at(q, 0) = static_cast<float>(q) / (count - 1);
  const LevelFrame f = halftone_cells(scene, table, o);
  for (int q = 0; q + 1 < count; ++q) {
    int raised = 0;
    for (int dy = 0; dy < n; ++dy) {
      for (int dx = 0; dx < n; ++dx) {
        const int a = f.at(q * n + dx, dy), b = f.at((q + 1) * n + dx, dy);
        ASSERT_GE(b, a) << "n=" << n << " q=" << q;
        raised += b - a;
      }
    }
    EXPECT_EQ(raised, 1) << "n=" << n << " q=" << q;
  }
}

TEST(Cells, DispersedAndClusteredOrdersAreNestedForEverySize) {
  for (int n = 2; n <= 8; ++n) {
    expect_nested(n, CellOrder::kDispersed, 2);
    expect_nested(n, CellOrder::kClustered, 3);
    EXPECT_TRUE(is_permutation_matrix(cell_order(n, CellOrder::kDispersed))) << n;
    EXPECT_TRUE(is_permutation_matrix(cell_order(n, CellOrder::kClustered))) << n;
  }
}

TEST(Cells, ClusteredOrderStartsInTheMiddleAndGrowsAsOneCluster) {
  const DitherMatrix m = cell_order(4, CellOrder::kClustered);
  // The first four pixels are the central 2×2.
  std::set<std::pair<int, int>> first;
  for (int x = 0; x < 4; ++x) {
    for (int y = 0; y < 4; ++y) {
      if (m(x, y) < 4) first.insert({x, y});
    }
  }
  EXPECT_EQ(first, (std::set<std::pair<int, int>>{{1, 1}, {1, 2}, {2, 1}, {2, 2}}));
}

TEST(Cells, RandomPatternsKeepTheCountAndDependOnlyOnTheSeed) {
  const LevelTable bilevel = LevelTable::linear(2);
  CellOptions o;
  o.n = 4;
  o.order = CellOrder::kRandom;
  o.seed = 7;
  const Frame<float> flat(64, 64, 1, 5.0f / 16.0f);
  const LevelFrame a = halftone_cells(flat, bilevel, o);
  const LevelFrame b = halftone_cells(flat, bilevel, o);
  EXPECT_EQ(a, b);
  std::set<std::vector<int>> patterns;
  for (int cy = 0; cy < 16; ++cy) {
    for (int cx = 0; cx < 16; ++cx) {
      std::vector<int> pattern;
      int on = 0;
      for (int dy = 0; dy < 4; ++dy) {
        for (int dx = 0; dx < 4; ++dx) {
          pattern.push_back(a.at(cx * 4 + dx, cy * 4 + dy));
          on += pattern.back();
        }
      }
      EXPECT_EQ(on, 5);
      patterns.insert(pattern);
    }
  }
  EXPECT_GT(patterns.size(), 100u) << "256 cells should draw many different equivalent patterns";
  o.seed = 8;
  EXPECT_NE(halftone_cells(flat, bilevel, o), a);
}

TEST(Cells, BlockModeShowsTheBlockMeanAndCropsAtTheEdge) {
  const LevelTable bilevel = LevelTable::linear(2);
  Frame<float> f(5, 3, 1, 0.0f);
  f.at(0, 0) = 1.0f;  // block (0,0) has mean 1/4: one pixel on
  CellOptions o;
  o.n = 2;
  const LevelFrame out = halftone_cells(f, bilevel, o);
  EXPECT_EQ(out.width(), 5);
  EXPECT_EQ(out.at(1, 0), 1);  // the seed's first pixel is top-right
  EXPECT_EQ(out.at(0, 0) + out.at(0, 1) + out.at(1, 1), 0);
}

TEST(Cells, ACellCroppedByTheEdgeRaisesTheNearestCountOfItsVisiblePixels) {
  // 5x5 with n = 2 and 3: the last column and row of cells are cropped to 1 or 2 pixels.
  const LevelTable bilevel = LevelTable::linear(2);
  for (int n : {2, 3}) {
    for (CellOrder order : {CellOrder::kDispersed, CellOrder::kClustered, CellOrder::kRandom}) {
      for (int step = 0; step <= 16; ++step) {
        const float v = step / 16.0f;
        CellOptions o;
        o.n = n;
        o.order = order;
        const LevelFrame out = halftone_cells(Frame<float>(5, 5, 1, v), bilevel, o);
        for (int y0 = 0; y0 < 5; y0 += n) {
          for (int x0 = 0; x0 < 5; x0 += n) {
            int on = 0, count = 0;
            for (int y = y0; y < std::min(y0 + n, 5); ++y) {
              for (int x = x0; x < std::min(x0 + n, 5); ++x) {
                on += out.at(x, y);
                ++count;
              }
            }
            EXPECT_EQ(on, std::lround(v * count)) << "n " << n << " v " << v << " cell " << x0 << "," << y0;
          }
        }
      }
    }
  }
}

TEST(Cells, ExpandingPastTheFrameLimitNamesTheMethodTheLimitAndTheFix) {
  // A 16384-wide display takes a ceil(16384 / 3) = 5462-pixel scene: whole 3x3 cells
  // would make 16386 device pixels.
  CellOptions o;
  o.n = 3;
  o.mode = CellMode::kExpand;
  try {
    halftone_cells(Frame<float>(5462, 1, 1, 0.5f), LevelTable::linear(2), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kLimit);
    const std::string what = e.what();
    EXPECT_NE(what.find("cell3-expand"), std::string::npos) << what;
    EXPECT_NE(what.find("16386x3"), std::string::npos) << what;
    EXPECT_NE(what.find("16384x16384"), std::string::npos) << what;
    EXPECT_NE(what.find("at most 16383x16383"), std::string::npos) << what;
    EXPECT_NE(what.find("method cell3"), std::string::npos) << what;
  }
}

TEST(Cells, SizeOutsideTwoToEightIsAnError) {
  EXPECT_THROW(cell_order(1, CellOrder::kDispersed), Error);
  EXPECT_THROW(cell_order(9, CellOrder::kDispersed), Error);
}

}  // namespace
}  // namespace phosphor::quantize
