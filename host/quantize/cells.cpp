#include "host/quantize/cells.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "driver/error.h"
#include "host/quantize/level_map.h"
#include "host/quantize/random_dither.h"

namespace phosphor::quantize {

DitherMatrix seed_cell_order_2x2() {
  // values[x·2 + y]: (0,0) top-left = 2, (0,1) bottom-left = 1, (1,0) top-right = 0,
  // (1,1) bottom-right = 3.
  return DitherMatrix{2, {2, 1, 0, 3}};
}

DitherMatrix cell_order(int n, CellOrder order) {
  if (n < 2 || n > 8) {
    throw Error(ErrorCode::kInvalidInput,
                "halftone cell size " + std::to_string(n) + " is outside 2..8; choose n in 2..8");
  }
  if (order == CellOrder::kClustered) return clustered_dot_matrix(n);
  if (n == 2) return seed_cell_order_2x2();
  if ((n & (n - 1)) == 0) {
    // Recursive nesting on the seed's 2×2 order, the same recursion as bayer_matrix().
    const DitherMatrix base = seed_cell_order_2x2();
    DitherMatrix m = base;
    while (m.n < n) {
      const int h = m.n;
      DitherMatrix next{2 * h, std::vector<int>(4 * h * h)};
      for (int i = 0; i < 2 * h; ++i) {
        for (int j = 0; j < 2 * h; ++j) next.values[i * 2 * h + j] = 4 * m(i % h, j % h) + base(i / h, j / h);
      }
      m = std::move(next);
    }
    return m;
  }
  return dispersed_matrix(n);
}

int cell_levels(int n, int display_levels) { return n * n * (display_levels - 1) + 1; }

int cell_value(float v, int n, const LevelTable& levels) {
  const LevelMap map(levels);
  int k;
  float f;
  map.bracket(v, k, f);
  return k * n * n + static_cast<int>(std::lround(f * n * n));
}

namespace {

// Writes the cell of value q whose top-left device pixel is (x0, y0), cropped to `out`.
void write_cell(LevelFrame& out, int x0, int y0, int n, int q, const std::vector<int>& rank) {
  const int cells = n * n;
  const int base = q / cells, raised = q % cells;
  for (int dy = 0; dy < n && y0 + dy < out.height(); ++dy) {
    uint8_t* row = out.row(y0 + dy);
    for (int dx = 0; dx < n && x0 + dx < out.width(); ++dx) {
      row[x0 + dx] = static_cast<uint8_t>(base + (rank[dx * n + dy] < raised ? 1 : 0));
    }
  }
}

// A random permutation of 0..n²-1 for cell (cx, cy), from the counter-based generator.
void random_rank(std::vector<int>& rank, int n, uint64_t seed, int cx, int cy) {
  std::iota(rank.begin(), rank.end(), 0);
  uint64_t state = pixel_hash(seed, static_cast<uint32_t>(cx), static_cast<uint32_t>(cy));
  for (int i = n * n - 1; i > 0; --i) {
    state = mix64(state + 0x9e3779b97f4a7c15ULL);
    const int j = static_cast<int>(state % static_cast<uint64_t>(i + 1));
    std::swap(rank[i], rank[j]);
  }
}

}  // namespace

LevelFrame halftone_cells(const Frame<float>& linear, const LevelTable& levels, const CellOptions& o) {
  const DitherMatrix order = cell_order(o.n, o.order == CellOrder::kRandom ? CellOrder::kDispersed : o.order);
  const int n = o.n;
  const LevelMap map(levels);
  const int top = levels.levels() - 1;
  const int cells = n * n;
  auto value_of = [&](float v) {
    int k;
    float f;
    map.bracket(v, k, f);
    return std::min(k * cells + static_cast<int>(std::lround(f * cells)), top * cells);
  };
  std::vector<int> rank = order.values;
  if (o.mode == CellMode::kExpand) {
    LevelFrame out(linear.width() * n, linear.height() * n, 1);
    for (int y = 0; y < linear.height(); ++y) {
      for (int x = 0; x < linear.width(); ++x) {
        if (o.order == CellOrder::kRandom) random_rank(rank, n, o.seed, x, y);
        write_cell(out, x * n, y * n, n, value_of(linear.at(x, y)), rank);
      }
    }
    return out;
  }
  LevelFrame out(linear.width(), linear.height(), 1);
  for (int y0 = 0; y0 < linear.height(); y0 += n) {
    for (int x0 = 0; x0 < linear.width(); x0 += n) {
      // The block's mean in linear light (cropped at the frame's edge).
      double sum = 0;
      int count = 0;
      for (int y = y0; y < std::min(y0 + n, linear.height()); ++y) {
        for (int x = x0; x < std::min(x0 + n, linear.width()); ++x) {
          sum += std::clamp(linear.at(x, y), map.min_intensity(), map.max_intensity());
          ++count;
        }
      }
      if (o.order == CellOrder::kRandom) random_rank(rank, n, o.seed, x0 / n, y0 / n);
      write_cell(out, x0, y0, n, value_of(static_cast<float>(sum / count)), rank);
    }
  }
  return out;
}

}  // namespace phosphor::quantize
