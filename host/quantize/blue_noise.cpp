#include "host/quantize/blue_noise.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "driver/error.h"
#include "host/quantize/random_dither.h"

namespace phosphor::quantize {

namespace {

// Energy of every pixel from the set pixels: `kernel` on the n×n torus, indexed by the
// wrapped offset (dy mod n)·n + (dx mod n).
class Energy {
 public:
  Energy(int n, std::vector<double> kernel)
      : n_(n), kernel_(std::move(kernel)), energy_(static_cast<size_t>(n) * n, 0.0) {}
  void add(int p, double sign) {
    const int px = p % n_, py = p / n_;
    for (int y = 0; y < n_; ++y) {
      const double* k = kernel_.data() + static_cast<size_t>((y - py + n_) % n_) * n_;
      double* e = energy_.data() + static_cast<size_t>(y) * n_;
      // dx = x - px wraps once: two straight runs instead of a modulo per pixel.
      for (int x = px; x < n_; ++x) e[x] += sign * k[x - px];
      for (int x = 0; x < px; ++x) e[x] += sign * k[x - px + n_];
    }
  }
  // The set pixel with the highest energy (tightest cluster) or the clear pixel with the
  // lowest (largest void); ties go to the first in raster order.
  int tightest(const std::vector<uint8_t>& on) const { return pick(on, 1, true); }
  int largest_void(const std::vector<uint8_t>& on) const { return pick(on, 0, false); }

 private:
  int pick(const std::vector<uint8_t>& on, uint8_t want, bool highest) const {
    int best = -1;
    for (size_t p = 0; p < on.size(); ++p) {
      if (on[p] != want) continue;
      if (best < 0 || (highest ? energy_[p] > energy_[best] + 1e-12 : energy_[p] < energy_[best] - 1e-12)) {
        best = static_cast<int>(p);
      }
    }
    return best;
  }
  int n_;
  std::vector<double> kernel_;
  std::vector<double> energy_;
};

void check_size(int n) {
  if (n < 4 || n > 256) {
    throw Error(ErrorCode::kInvalidInput,
                "blue-noise matrix size " + std::to_string(n) + " is outside 4..256; choose a size in that range");
  }
}

std::vector<double> gaussian_on_torus(int n, double sigma) {
  std::vector<double> kernel(static_cast<size_t>(n) * n);
  for (int dy = 0; dy < n; ++dy) {
    for (int dx = 0; dx < n; ++dx) {
      const int wx = std::min(dx, n - dx), wy = std::min(dy, n - dy);
      kernel[dy * n + dx] = std::exp(-(wx * wx + wy * wy) / (2 * sigma * sigma));
    }
  }
  return kernel;
}

// The eye's PSF on the torus: what it makes of one lit pixel at the origin, with the
// filter applied on the tile's DFT grid (exactly periodic).
std::vector<double> eye_on_torus(int n, const metrics::ViewingCondition& viewing) {
  Frame<double> dot(n, n, 1, 0.0);
  dot.at(0, 0) = 1.0;
  return metrics::EyeFilter(n, n, viewing).see(dot).samples();
}

DitherMatrix generate(int n, std::vector<double> kernel, uint64_t seed) {
  const int total = n * n;
  std::vector<uint8_t> on(total, 0);
  Energy energy(n, std::move(kernel));
  // Initial pattern: about a tenth of the pixels, drawn with the counter-based generator.
  const int initial = std::max(1, total / 10);
  int placed = 0;
  for (uint64_t i = 0; placed < initial; ++i) {
    const int p = static_cast<int>(pixel_hash(seed, i, 0xb1e) % static_cast<uint64_t>(total));
    if (!on[p]) {
      on[p] = 1;
      energy.add(p, 1.0);
      ++placed;
    }
  }
  // Relax: move the tightest cluster into the largest void until that changes nothing.
  for (int guard = 0; guard < 4 * total; ++guard) {
    const int cluster = energy.tightest(on);
    if (cluster < 0) break;  // never: the initial pattern has at least one pixel
    on[cluster] = 0;
    energy.add(cluster, -1.0);
    const int gap = energy.largest_void(on);
    on[gap] = 1;
    energy.add(gap, 1.0);
    if (gap == cluster) break;
  }
  DitherMatrix m{n, std::vector<int>(total, 0)};
  auto set_rank = [&](int p, int rank) { m.values[(p % n) * n + p / n] = rank; };  // D(x, y)
  // Phase 1: ranks below the prototype, by removing tightest clusters from a copy.
  {
    std::vector<uint8_t> copy = on;
    Energy e = energy;
    for (int rank = placed - 1; rank >= 0; --rank) {
      const int cluster = e.tightest(copy);
      copy[cluster] = 0;
      e.add(cluster, -1.0);
      set_rank(cluster, rank);
    }
  }
  // Phases 2 and 3: ranks above it, by filling largest voids. (Past half full, the
  // tightest cluster of clear pixels is the clear pixel of least energy from the set
  // ones, because the Gaussian's total over the torus is constant — the same pick.)
  for (int rank = placed; rank < total; ++rank) {
    const int gap = energy.largest_void(on);
    on[gap] = 1;
    energy.add(gap, 1.0);
    set_rank(gap, rank);
  }
  return m;
}

}  // namespace

DitherMatrix void_and_cluster(int n, double sigma, uint64_t seed) {
  check_size(n);
  if (!(sigma >= 0.5 && sigma <= n)) {
    throw Error(ErrorCode::kInvalidInput, "void-and-cluster sigma " + std::to_string(sigma) +
                                              " px is outside [0.5, n]; Ulichney's is 1.5");
  }
  return generate(n, gaussian_on_torus(n, sigma), seed);
}

DitherMatrix void_and_cluster_for_eye(int n, const metrics::ViewingCondition& viewing, uint64_t seed) {
  check_size(n);
  return generate(n, eye_on_torus(n, viewing), seed);
}

const DitherMatrix& gaussian_blue_noise_64() {
  static const DitherMatrix matrix = void_and_cluster(64, 1.5, 1);
  return matrix;
}

const DitherMatrix& blue_noise_64() {
  static const DitherMatrix matrix = void_and_cluster_for_eye(64, metrics::ViewingCondition{}, 1);
  return matrix;
}

}  // namespace phosphor::quantize
