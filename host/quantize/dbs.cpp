#include "host/quantize/dbs.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "host/quantize/blue_noise.h"
#include "host/quantize/error_diffusion.h"
#include "host/quantize/level_map.h"
#include "host/quantize/ordered.h"

namespace phosphor::quantize {

namespace {

// c_pp = p ⋆ p on a (4r+1)² square.
std::vector<float> autocorrelation(const metrics::Psf& p, int& radius) {
  const int r = p.radius;
  radius = 2 * r;
  const int side = 2 * radius + 1;
  std::vector<float> c(static_cast<size_t>(side) * side, 0.0f);
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      double acc = 0;
      for (int y = -r; y <= r; ++y) {
        const int y2 = y + dy;
        if (y2 < -r || y2 > r) continue;
        for (int x = -r; x <= r; ++x) {
          const int x2 = x + dx;
          if (x2 < -r || x2 > r) continue;
          acc += static_cast<double>(p.at(x, y)) * p.at(x2, y2);
        }
      }
      c[(dy + radius) * side + dx + radius] = static_cast<float>(acc);
    }
  }
  return c;
}

}  // namespace

LevelFrame direct_binary_search(const Frame<float>& linear, const LevelTable& levels, const DbsOptions& o,
                                DbsStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const int w = linear.width(), h = linear.height();
  LevelFrame out = o.start == DbsStart::kBlueNoise ? ordered_dither(linear, levels, blue_noise_64())
                                                   : error_diffusion(linear, levels, DiffusionOptions{});
  if (w == 0 || h == 0) return out;
  const LevelMap map(levels);
  const int top = levels.levels() - 1;
  int R;
  const std::vector<float> cpp = autocorrelation(metrics::nasanen_psf(o.viewing), R);
  const int side = 2 * R + 1;
  const float c0 = cpp[R * side + R];
  // c_pe over the image plus an R-pixel margin: the error is zero outside the image, but
  // its filtered image spills over, and keeping the spill makes every update a plain
  // rectangle with no clipping.
  const int pw = w + 2 * R, ph = h + 2 * R;
  std::vector<float> cpe(static_cast<size_t>(pw) * ph, 0.0f);
  auto cpe_at = [&](int x, int y) -> float& { return cpe[static_cast<size_t>(y + R) * pw + x + R]; };
  auto add_change = [&](int x, int y, float a) {
    for (int dy = 0; dy < side; ++dy) {
      float* row = &cpe[static_cast<size_t>(y + dy) * pw + x];
      const float* k = &cpp[static_cast<size_t>(dy) * side];
      for (int dx = 0; dx < side; ++dx) row[dx] += a * k[dx];
    }
  };
  std::vector<float> target(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float v = std::clamp(linear.at(x, y), map.min_intensity(), map.max_intensity());
      target[static_cast<size_t>(y) * w + x] = v;
      const float e = map.intensity(out.at(x, y)) - v;
      if (e != 0.0f) add_change(x, y, e);
    }
  }
  auto error_now = [&] {
    // E = Σ e·c_pe over the image (e zero outside): Σ_m e_m (c_pp * e)_m = Σ (p * e)².
    double sum = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        sum += (map.intensity(out.at(x, y)) - target[static_cast<size_t>(y) * w + x]) * cpe_at(x, y);
      }
    }
    return sum / (static_cast<double>(w) * h);
  };
  if (stats) stats->error.push_back(error_now());
  constexpr int kNeighbours[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  for (int pass = 0; pass < o.max_passes; ++pass) {
    size_t changes = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const int k = out.at(x, y);
        const float im = map.intensity(k);
        const float cm = cpe_at(x, y);
        float best = -1e-9f;  // only a strict improvement counts
        int best_kind = -1;   // 0..7: swap with neighbour; 8: toggle down; 9: toggle up
        float best_a = 0.0f;
        for (int t = 0; t < 2; ++t) {
          const int nk = t == 0 ? k - 1 : k + 1;
          if (nk < 0 || nk > top) continue;
          const float a = map.intensity(nk) - im;
          const float d = 2.0f * a * cm + a * a * c0;
          if (d < best) {
            best = d;
            best_kind = 8 + t;
            best_a = a;
          }
        }
        for (int n = 0; n < 8; ++n) {
          const int nx = x + kNeighbours[n][0], ny = y + kNeighbours[n][1];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int kn = out.at(nx, ny);
          if (kn == k) continue;
          const float a = map.intensity(kn) - im;  // pixel m gains a, neighbour loses it
          const float cross = cpp[(kNeighbours[n][1] + R) * side + kNeighbours[n][0] + R];
          const float d = 2.0f * a * (cm - cpe_at(nx, ny)) + 2.0f * a * a * (c0 - cross);
          if (d < best) {
            best = d;
            best_kind = n;
            best_a = a;
          }
        }
        if (best_kind < 0) continue;
        ++changes;
        if (best_kind >= 8) {
          out.at(x, y) = static_cast<uint8_t>(best_kind == 8 ? k - 1 : k + 1);
          add_change(x, y, best_a);
        } else {
          const int nx = x + kNeighbours[best_kind][0], ny = y + kNeighbours[best_kind][1];
          out.at(x, y) = out.at(nx, ny);
          out.at(nx, ny) = static_cast<uint8_t>(k);
          add_change(x, y, best_a);
          add_change(nx, ny, -best_a);
        }
      }
    }
    if (stats) {
      stats->passes = pass + 1;
      stats->changes.push_back(changes);
      stats->error.push_back(error_now());
    }
    if (changes < o.stop_fraction * static_cast<double>(w) * h) break;
    if (o.budget_ms > 0) {
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (ms >= o.budget_ms) break;
    }
  }
  return out;
}

}  // namespace phosphor::quantize
