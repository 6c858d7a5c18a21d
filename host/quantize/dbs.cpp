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

using Clock = std::chrono::steady_clock;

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

// One stage of the search: the halftone `out` optimised for one viewing condition.
class Search {
 public:
  Search(const std::vector<float>& target, LevelFrame& out, const LevelMap& map,
         const metrics::ViewingCondition& viewing)
      : target_(target), out_(out), map_(map), w_(out.width()), h_(out.height()) {
    cpp_ = autocorrelation(metrics::nasanen_psf(viewing), R_);
    side_ = 2 * R_ + 1;
    c0_ = cpp_[R_ * side_ + R_];
    // c_pe over the image plus an R-pixel margin: the error is zero outside the image,
    // but its filtered image spills over, and keeping the spill makes every update a
    // plain rectangle with no clipping.
    pw_ = w_ + 2 * R_;
    cpe_.assign(static_cast<size_t>(pw_) * (h_ + 2 * R_), 0.0f);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        const float e = error_at(x, y);
        if (e != 0.0f) add_change(x, y, e);
      }
    }
  }

  // E / N: Σ e·c_pe over the image (e zero outside) = Σ_m e_m (c_pp * e)_m = Σ (p * e)².
  double error() const {
    double sum = 0;
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) sum += static_cast<double>(error_at(x, y)) * cpe_at(x, y);
    }
    return sum / (static_cast<double>(w_) * h_);
  }

  // One pass over every pixel in raster order; returns the number of accepted changes.
  size_t pass() {
    constexpr int kNeighbours[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    const int top = map_.levels() - 1;
    size_t changes = 0;
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        const int k = out_.at(x, y);
        const float im = map_.intensity(k);
        const float cm = cpe_at(x, y);
        float best = -1e-9f;  // only a strict improvement counts
        int best_kind = -1;   // 0..7: swap with neighbour; 8: toggle down; 9: toggle up
        float best_a = 0.0f;
        for (int t = 0; t < 2; ++t) {
          const int nk = t == 0 ? k - 1 : k + 1;
          if (nk < 0 || nk > top) continue;
          const float a = map_.intensity(nk) - im;
          const float d = 2.0f * a * cm + a * a * c0_;
          if (d < best) {
            best = d;
            best_kind = 8 + t;
            best_a = a;
          }
        }
        for (int n = 0; n < 8; ++n) {
          const int nx = x + kNeighbours[n][0], ny = y + kNeighbours[n][1];
          if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
          const int kn = out_.at(nx, ny);
          if (kn == k) continue;
          const float a = map_.intensity(kn) - im;  // pixel m gains a, neighbour loses it
          const float cross = cpp_[(kNeighbours[n][1] + R_) * side_ + kNeighbours[n][0] + R_];
          const float d = 2.0f * a * (cm - cpe_at(nx, ny)) + 2.0f * a * a * (c0_ - cross);
          if (d < best) {
            best = d;
            best_kind = n;
            best_a = a;
          }
        }
        if (best_kind < 0) continue;
        ++changes;
        if (best_kind >= 8) {
          out_.at(x, y) = static_cast<uint8_t>(best_kind == 8 ? k - 1 : k + 1);
          add_change(x, y, best_a);
        } else {
          const int nx = x + kNeighbours[best_kind][0], ny = y + kNeighbours[best_kind][1];
          out_.at(x, y) = out_.at(nx, ny);
          out_.at(nx, ny) = static_cast<uint8_t>(k);
          add_change(x, y, best_a);
          add_change(nx, ny, -best_a);
        }
      }
    }
    return changes;
  }

 private:
  float error_at(int x, int y) const {
    return map_.intensity(out_.at(x, y)) - target_[static_cast<size_t>(y) * w_ + x];
  }
  float cpe_at(int x, int y) const { return cpe_[static_cast<size_t>(y + R_) * pw_ + x + R_]; }
  void add_change(int x, int y, float a) {
    for (int dy = 0; dy < side_; ++dy) {
      float* row = &cpe_[static_cast<size_t>(y + dy) * pw_ + x];
      const float* k = &cpp_[static_cast<size_t>(dy) * side_];
      for (int dx = 0; dx < side_; ++dx) row[dx] += a * k[dx];
    }
  }

  const std::vector<float>& target_;
  LevelFrame& out_;
  const LevelMap& map_;
  const int w_, h_;
  std::vector<float> cpp_, cpe_;
  int R_ = 0, side_ = 0, pw_ = 0;
  float c0_ = 0;
};

}  // namespace

LevelFrame direct_binary_search(const Frame<float>& linear, const LevelTable& levels, const DbsOptions& o,
                                DbsStats* stats) {
  const auto start = Clock::now();
  const int w = linear.width(), h = linear.height();
  LevelFrame out = o.start == DbsStart::kBlueNoise ? ordered_dither(linear, levels, gaussian_blue_noise_64())
                                                   : error_diffusion(linear, levels, DiffusionOptions{});
  if (w == 0 || h == 0) return out;
  const LevelMap map(levels);
  std::vector<float> target(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      target[static_cast<size_t>(y) * w + x] = std::clamp(linear.at(x, y), map.min_intensity(), map.max_intensity());
    }
  }
  std::vector<metrics::ViewingCondition> stages;
  if (o.warmup_ratio > 0 && o.warmup_ratio != 1.0) {
    metrics::ViewingCondition nearer = o.viewing;
    nearer.scale *= o.warmup_ratio;
    stages.push_back(nearer);
  }
  stages.push_back(o.viewing);
  for (size_t s = 0; s < stages.size(); ++s) {
    const bool warmup = s + 1 < stages.size();
    // The warm-up gets at most half the time budget: the result must end optimised for
    // the declared viewer.
    const double stage_budget = warmup ? o.budget_ms / 2 : o.budget_ms;
    Search search(target, out, map, stages[s]);
    if (stats) stats->error.push_back(search.error());
    for (int pass = 0; pass < o.max_passes; ++pass) {
      const size_t changes = search.pass();
      if (stats) {
        ++stats->passes;
        if (warmup) ++stats->warmup_passes;
        stats->changes.push_back(changes);
        stats->error.push_back(search.error());
      }
      if (o.budget_ms > 0 &&
          std::chrono::duration<double, std::milli>(Clock::now() - start).count() >= stage_budget) {
        break;
      }
      if (changes < o.stop_fraction * static_cast<double>(w) * h) break;
    }
  }
  return out;
}

}  // namespace phosphor::quantize
