// Ordered dithering: thresholding against a position-dependent dither matrix, multilevel
// against a LevelTable, thresholds placed in linear light.
#pragma once

#include <vector>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"

namespace phosphor::quantize {

// A square n×n matrix holding each of 0..n²-1 once, indexed D(i, j) with
// i = x mod n and j = y mod n, as the seed writes it.
struct DitherMatrix {
  int n = 0;
  std::vector<int> values;  // values[i * n + j] = D(i, j)
  int operator()(int i, int j) const { return values[i * n + j]; }
};

// The seed's 2×2 matrix D = [[3, 1], [0, 2]].
DitherMatrix seed_matrix_2x2();

// Between the two levels k, k+1 that bracket I in linear light, the pixel takes k+1 when
// q > D(i, j), where q = round(n²·f) and f = (I - I_k)/(I_{k+1} - I_k): for a bilevel
// display this is the seed's "turn on pixel if I > D(i,j)" with I on the cell's n²+1
// levels. Intensities outside [I_0, I_{L-1}] are saturated first.
LevelFrame ordered_dither(const Frame<float>& linear, const LevelTable& levels,
                          const DitherMatrix& matrix);

}  // namespace phosphor::quantize
