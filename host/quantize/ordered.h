// Ordered dithering: thresholding against a position-dependent dither matrix, multilevel
// against a LevelTable, thresholds placed in linear light. The matrices — the seed's
// 2×2 D, recursive Bayer up to 64×64, clustered-dot screens and void-and-cluster blue
// noise (blue_noise.h) — are all a DitherMatrix.
#pragma once

#include <string>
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
  // The rank at image position (x, y): D(x mod n, y mod n).
  int at(int x, int y) const { return values[(x % n) * n + (y % n)]; }
};

// True when the matrix holds each of 0..n²-1 exactly once.
bool is_permutation_matrix(const DitherMatrix& m);

// The seed's 2×2 matrix D = [[3, 1], [0, 2]].
DitherMatrix seed_matrix_2x2();
// Recursive Bayer matrix of size n = 2, 4, …, 64 (a power of two), built from the seed's
// D as its 2×2 base: D_2n(i, j) = 4·D_n(i mod n, j mod n) + D_2(i div n, j div n). For
// n = 2 it is the seed's D. Throws Error(kInvalidInput) for other sizes.
DitherMatrix bayer_matrix(int n);
// Clustered-dot screen of size n (2..16): the dot grows from the cell centre outwards,
// ranked by distance with ties broken by angle, so successive thresholds join one cluster.
DitherMatrix clustered_dot_matrix(int n);
// A dispersed order for any n (2..16): Bayer for powers of two, otherwise a greedy
// farthest-point order on the n×n torus (each next pixel is the one least crowded by the
// pixels already taken, measured with a Gaussian of σ = 1.5 wrapping around the cell).
DitherMatrix dispersed_matrix(int n);

// Between the two levels k, k+1 that bracket I in linear light, the pixel takes k+1 when
// q > D(i, j), where q = round(n²·f) and f = (I - I_k)/(I_{k+1} - I_k): for a bilevel
// display this is the seed's "turn on pixel if I > D(i,j)" with I on the cell's n²+1
// levels. Intensities outside [I_0, I_{L-1}] are saturated first.
LevelFrame ordered_dither(const Frame<float>& linear, const LevelTable& levels,
                          const DitherMatrix& matrix);

}  // namespace phosphor::quantize
