#include "host/quantize/ordered.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "driver/error.h"
#include "host/quantize/level_map.h"

namespace phosphor::quantize {

bool is_permutation_matrix(const DitherMatrix& m) {
  if (m.n <= 0 || m.values.size() != static_cast<size_t>(m.n) * m.n) return false;
  std::vector<int> sorted = m.values;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (sorted[i] != static_cast<int>(i)) return false;
  }
  return true;
}

DitherMatrix seed_matrix_2x2() { return DitherMatrix{2, {3, 1, 0, 2}}; }

DitherMatrix bayer_matrix(int n) {
  if (n < 2 || n > 64 || (n & (n - 1)) != 0) {
    throw Error(ErrorCode::kInvalidInput, "Bayer matrix size " + std::to_string(n) +
                                              " is not a power of two in 2..64; use 2, 4, 8, 16, 32 or 64");
  }
  const DitherMatrix d2 = seed_matrix_2x2();
  DitherMatrix m = d2;
  while (m.n < n) {
    const int h = m.n;
    DitherMatrix next{2 * h, std::vector<int>(4 * h * h)};
    for (int i = 0; i < 2 * h; ++i) {
      for (int j = 0; j < 2 * h; ++j) {
        next.values[i * 2 * h + j] = 4 * m(i % h, j % h) + d2(i / h, j / h);
      }
    }
    m = std::move(next);
  }
  return m;
}

namespace {
void check_cell_size(int n, const char* what) {
  if (n < 2 || n > 16) {
    throw Error(ErrorCode::kInvalidInput, std::string(what) + " size " + std::to_string(n) +
                                              " is outside 2..16; choose a size in that range");
  }
}
}  // namespace

DitherMatrix clustered_dot_matrix(int n) {
  check_cell_size(n, "clustered-dot screen");
  const double c = (n - 1) / 2.0;
  std::vector<int> order(n * n);
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int p) {
    const double dx = p / n - c, dy = p % n - c;  // p = x·n + y
    return std::make_pair(std::round((dx * dx + dy * dy) * 1e6), std::atan2(dy, dx));
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  DitherMatrix m{n, std::vector<int>(n * n)};
  for (int r = 0; r < n * n; ++r) m.values[order[r]] = r;
  return m;
}

DitherMatrix dispersed_matrix(int n) {
  check_cell_size(n, "dispersed cell");
  if ((n & (n - 1)) == 0) return bayer_matrix(n);
  // Greedy farthest-point order: energy[p] = Σ over taken q of exp(-d²/2σ²) on the torus.
  const double sigma = 1.5;
  std::vector<double> energy(n * n, 0.0);
  std::vector<bool> taken(n * n, false);
  DitherMatrix m{n, std::vector<int>(n * n)};
  for (int r = 0; r < n * n; ++r) {
    int best = -1;
    for (int p = 0; p < n * n; ++p) {
      if (!taken[p] && (best < 0 || energy[p] < energy[best] - 1e-12)) best = p;
    }
    taken[best] = true;
    m.values[best] = r;
    const int bx = best / n, by = best % n;
    for (int p = 0; p < n * n; ++p) {
      int dx = std::abs(p / n - bx), dy = std::abs(p % n - by);
      dx = std::min(dx, n - dx);
      dy = std::min(dy, n - dy);
      energy[p] += std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma));
    }
  }
  return m;
}

LevelFrame ordered_dither(const Frame<float>& linear, const LevelTable& levels,
                          const DitherMatrix& m) {
  LevelFrame out(linear.width(), linear.height(), 1);
  const LevelMap map(levels);
  const int n = m.n;
  // q = round(n²·f) > D  ⟺  n²·f >= D + ½: the threshold of rank D sits at (D + ½)/n².
  std::vector<float> threshold(m.values.size());
  for (size_t i = 0; i < m.values.size(); ++i) {
    threshold[i] = static_cast<float>((m.values[i] + 0.5) / (static_cast<double>(n) * n));
  }
  std::vector<float> row_threshold(n);
  for (int y = 0; y < linear.height(); ++y) {
    const float* src = linear.row(y);
    uint8_t* dst = out.row(y);
    const int j = y % n;
    for (int i = 0; i < n; ++i) row_threshold[i] = threshold[i * n + j];
    int i = 0;
    for (int x = 0; x < linear.width(); ++x) {
      int k;
      float f;
      map.bracket(src[x], k, f);
      dst[x] = static_cast<uint8_t>(k + (f >= row_threshold[i] ? 1 : 0));
      if (++i == n) i = 0;
    }
  }
  return out;
}

}  // namespace phosphor::quantize
