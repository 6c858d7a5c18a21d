#include "host/quantize/cells.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "driver/error.h"
#include "driver/limits.h"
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

// Writes the cell whose top-left device pixel is (x0, y0), cropped to `out`: every pixel
// at level `base`, raised to base+1 where its rank is below `cutoff`.
void write_cell(LevelFrame& out, int x0, int y0, int n, int base, int cutoff, const std::vector<int>& rank) {
  for (int dy = 0; dy < n && y0 + dy < out.height(); ++dy) {
    uint8_t* row = out.row(y0 + dy);
    for (int dx = 0; dx < n && x0 + dx < out.width(); ++dx) {
      row[x0 + dx] = static_cast<uint8_t>(base + (rank[dx * n + dy] < cutoff ? 1 : 0));
    }
  }
}

// The rank cutoff that raises round(f·c) of a cell's c visible pixels, in rank order: a
// cell cropped by the frame's edge shows its block's mean as nearly as its c pixels can
// (a whole cell: c = n², cutoff = round(f·n²), the cell value's remainder).
int visible_cutoff(float f, int n, int visible_w, int visible_h, const std::vector<int>& rank,
                   std::vector<int>& scratch) {
  const int c = visible_w * visible_h;
  const int raised = static_cast<int>(std::lround(f * c));
  if (c == n * n) return raised;
  if (raised == c) return n * n;
  scratch.clear();
  for (int dx = 0; dx < visible_w; ++dx) {
    for (int dy = 0; dy < visible_h; ++dy) scratch.push_back(rank[dx * n + dy]);
  }
  std::nth_element(scratch.begin(), scratch.begin() + raised, scratch.end());
  return scratch[raised];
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
  std::vector<int> rank = order.values, scratch;
  if (o.mode == CellMode::kExpand) {
    if (static_cast<long>(linear.width()) * n > kMaxFrameWidth ||
        static_cast<long>(linear.height()) * n > kMaxFrameHeight) {
      const char* suffix = o.order == CellOrder::kClustered ? "-clustered" : o.order == CellOrder::kRandom ? "-random" : "";
      const std::string name = "cell" + std::to_string(n) + suffix + "-expand";
      throw Error(ErrorCode::kLimit,
                  name + ": " + std::to_string(linear.width()) + "x" + std::to_string(linear.height()) +
                      " scene pixels as whole " + std::to_string(n) + "x" + std::to_string(n) + " cells make " +
                      std::to_string(static_cast<long>(linear.width()) * n) + "x" +
                      std::to_string(static_cast<long>(linear.height()) * n) +
                      " device pixels, past the frame limit " + std::to_string(kMaxFrameWidth) + "x" +
                      std::to_string(kMaxFrameHeight) + "; use a display (or --size) at most " +
                      std::to_string(kMaxFrameWidth / n * n) + "x" + std::to_string(kMaxFrameHeight / n * n) +
                      " (whole cells), or the same-resolution method cell" + std::to_string(n) + suffix);
    }
    LevelFrame out(linear.width() * n, linear.height() * n, 1);
    for (int y = 0; y < linear.height(); ++y) {
      for (int x = 0; x < linear.width(); ++x) {
        if (o.order == CellOrder::kRandom) random_rank(rank, n, o.seed, x, y);
        int k;
        float f;
        map.bracket(linear.at(x, y), k, f);
        write_cell(out, x * n, y * n, n, k, visible_cutoff(f, n, n, n, rank, scratch), rank);
      }
    }
    return out;
  }
  LevelFrame out(linear.width(), linear.height(), 1);
  for (int y0 = 0; y0 < linear.height(); y0 += n) {
    for (int x0 = 0; x0 < linear.width(); x0 += n) {
      // The block's mean in linear light (cropped at the frame's edge).
      const int vw = std::min(n, linear.width() - x0), vh = std::min(n, linear.height() - y0);
      double sum = 0;
      for (int y = y0; y < y0 + vh; ++y) {
        for (int x = x0; x < x0 + vw; ++x) sum += std::clamp(linear.at(x, y), map.min_intensity(), map.max_intensity());
      }
      if (o.order == CellOrder::kRandom) random_rank(rank, n, o.seed, x0 / n, y0 / n);
      int k;
      float f;
      map.bracket(static_cast<float>(sum / (vw * vh)), k, f);
      write_cell(out, x0, y0, n, k, visible_cutoff(f, n, vw, vh, rank, scratch), rank);
    }
  }
  return out;
}

}  // namespace phosphor::quantize
