// Halftone cells: an n×n block of device pixels shows one of n²(L−1)+1 intensities
// (n²+1 on a bilevel display; 13 for the seed's 2×2 cell on a four-level display). A
// cell value q = b·n² + r lights every pixel of the cell at level b and raises r of them
// to b+1, chosen by the cell's pattern order: nested ("successively higher grid patterns
// with the same pixels set"), dispersed or clustered, or a seeded random choice among the
// equivalent patterns with the same r.
#pragma once

#include <cstdint>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"
#include "host/quantize/ordered.h"

namespace phosphor::quantize {

enum class CellOrder {
  kDispersed,  // nested, dispersed dots (the seed's 2×2 order; Bayer-like for larger n)
  kClustered,  // nested, one dot growing from the cell centre
  kRandom,     // each cell draws its own pattern among the equivalent ones (seeded)
};

enum class CellMode {
  kBlock,   // same resolution: each n×n block of the frame shows the block's mean
  kExpand,  // each scene pixel becomes an n×n block of device pixels (output n× larger)
};

// The nested order of the seed's 2×2 table: the pixel raised at step r = 1, 2, 3, 4 is
// top-right, bottom-left, top-left, bottom-right (rank matrix D(x, y), 0 first).
DitherMatrix seed_cell_order_2x2();
// The pattern order used for n (2..8) and the given nested order.
DitherMatrix cell_order(int n, CellOrder order);

// Number of intensities an n×n cell shows on an L-level display: n²(L−1)+1.
int cell_levels(int n, int display_levels);
// The cell value nearest to v in linear light: q = k·n² + round(f·n²).
int cell_value(float v, int n, const LevelTable& levels);

struct CellOptions {
  int n = 2;
  CellOrder order = CellOrder::kDispersed;
  CellMode mode = CellMode::kBlock;
  uint64_t seed = 1;  // for CellOrder::kRandom
};

LevelFrame halftone_cells(const Frame<float>& linear, const LevelTable& levels, const CellOptions& options);

}  // namespace phosphor::quantize
