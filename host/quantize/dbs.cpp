#include "host/quantize/dbs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "driver/error.h"
#include "host/quantize/blue_noise.h"
#include "host/quantize/error_diffusion.h"
#include "host/quantize/level_map.h"
#include "host/quantize/ordered.h"

namespace phosphor::quantize {

namespace {

using Clock = std::chrono::steady_clock;

// c_pe's rows are updated in blocks of this many floats (one AVX2 register; two SSE2):
// c_pp's rows are zero-padded to a multiple of it, so the update has no scalar tail.
constexpr int kBlock = 8;

// dst[y·dst_pitch + x] += a · src[y·src_pitch + x] for y < rows, x < blocks·kBlock. Built
// for AVX-512 and AVX2 too and picked at load time; without FMA contraction (ISO C++ mode)
// every build rounds the same, so the halftone does not depend on the CPU.
__attribute__((target_clones("arch=skylake-avx512", "arch=haswell", "default")))
void add_scaled_rows(float* dst, size_t dst_pitch, const float* src, size_t src_pitch, int rows, int blocks, float a) {
  for (int y = 0; y < rows; ++y) {
    float* __restrict d = dst + static_cast<size_t>(y) * dst_pitch;
    const float* __restrict s = src + static_cast<size_t>(y) * src_pitch;
    for (int b = 0; b < blocks; ++b) {
      for (int i = 0; i < kBlock; ++i) d[b * kBlock + i] += a * s[b * kBlock + i];
    }
  }
}

constexpr int kNeighbours[8][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};

// out += k ⋆ in over the "valid" region: in is w × h, out (w − 2r) × (h − 2r), k (2r+1)²
// row-major. The inner loop runs along contiguous rows; built for AVX-512 and AVX2 too.
__attribute__((target_clones("arch=skylake-avx512", "arch=haswell", "default")))
void convolve_valid(const float* in, int w, int h, const float* k, int r, float* out) {
  const int ow = w - 2 * r, side = 2 * r + 1;
  for (int y = 0; y < h - 2 * r; ++y) {
    float* __restrict o = out + static_cast<size_t>(y) * ow;
    for (int ky = 0; ky < side; ++ky) {
      const float* row = in + static_cast<size_t>(y + ky) * w;
      for (int kx = 0; kx < side; ++kx) {
        const float kv = k[ky * side + kx];
        const float* __restrict src = row + kx;
        for (int x = 0; x < ow; ++x) o[x] += kv * src[x];
      }
    }
  }
}

uint64_t mix64(uint64_t z) {  // SplitMix64's finaliser: a counter-based hash
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// One stage of the search: the halftone `out` optimised for one viewing condition.
class Search {
 public:
  Search(const std::vector<float>& target, LevelFrame& out, const LevelMap& map,
         const metrics::ViewingCondition& viewing)
      : target_(target), out_(out), map_(map), w_(out.width()), h_(out.height()) {
    const metrics::Psf p = metrics::nasanen_psf(viewing);
    R_ = 2 * p.radius;  // c_pp = p ⋆ p reaches twice as far as p
    side_ = 2 * R_ + 1;
    blocks_ = (side_ + kBlock - 1) / kBlock;
    kw_ = blocks_ * kBlock;
    cpp_.assign(static_cast<size_t>(kw_) * side_, 0.0f);  // rows zero-padded to kw_
    for (int dy = -R_; dy <= R_; ++dy) {
      for (int dx = -R_; dx <= R_; ++dx) {
        double acc = 0;
        for (int y = std::max(-p.radius, -p.radius - dy); y <= std::min(p.radius, p.radius - dy); ++y) {
          for (int x = std::max(-p.radius, -p.radius - dx); x <= std::min(p.radius, p.radius - dx); ++x) {
            acc += static_cast<double>(p.at(x, y)) * p.at(x + dx, y + dy);
          }
        }
        cpp_[static_cast<size_t>(dy + R_) * kw_ + dx + R_] = static_cast<float>(acc);
      }
    }
    // c_pe over the image plus an R-pixel margin (and the row padding on the right): the
    // error is zero outside the image, but its filtered image spills over, and keeping
    // the spill makes every update a plain rectangle with no clipping.
    pw_ = w_ + 2 * R_ + (kw_ - side_);
    cpe_.assign(static_cast<size_t>(pw_) * (h_ + 2 * R_), 0.0f);
    // c_pe = c_pp * e = p * (p * e), p symmetric: two (2r+1)² convolutions per pixel
    // instead of one (4r+1)² one, each over the error framed by zeros wide enough that
    // the margin's c_pe is complete too.
    const int r = p.radius;
    const int ew = w_ + 8 * r, eh = h_ + 8 * r;
    std::vector<float> framed(static_cast<size_t>(ew) * eh, 0.0f);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) framed[static_cast<size_t>(y + 4 * r) * ew + x + 4 * r] = error_at(x, y);
    }
    std::vector<float> once(static_cast<size_t>(ew - 2 * r) * (eh - 2 * r), 0.0f);
    convolve_valid(framed.data(), ew, eh, p.weights.data(), r, once.data());
    std::vector<float> twice(static_cast<size_t>(ew - 4 * r) * (eh - 4 * r), 0.0f);
    convolve_valid(once.data(), ew - 2 * r, eh - 2 * r, p.weights.data(), r, twice.data());
    for (int y = 0; y < h_ + 2 * R_; ++y) {
      std::copy_n(&twice[static_cast<size_t>(y) * (ew - 4 * r)], w_ + 2 * R_, &cpe_[static_cast<size_t>(y) * pw_]);
    }
    c0_ = cpp_at(0, 0);
    for (int n = 0; n < 8; ++n) {
      const int dx = kNeighbours[n][0], dy = kNeighbours[n][1];
      swap_self_[n] = 2.0f * (c0_ - cpp_at(dx, dy));
      level_offset_[n] = dy * w_ + dx;
      cpe_offset_[n] = dy * pw_ + dx;
    }
    for (int k = 0; k < map_.levels(); ++k) intensity_.push_back(map_.intensity(k));
    top_ = map_.levels() - 1;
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
    size_t changes = 0;
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) changes += improve(x, y) < 0.0f;
    }
    return changes;
  }

  // Iterated local search, one round over the image in tiles (the grid offset by `round`):
  // in each tile toggle `kicks` pixels chosen by a counter-based hash, let the search
  // re-descend over the tile and a margin, and keep the result only if the exact change
  // of E (the sum of the moves' own changes) is negative; otherwise undo it. Returns the
  // number of tiles kept.
  size_t perturb_round(const DbsPerturbation& p, int round) {
    const int tile = p.tile;
    const uint64_t seed = mix64(static_cast<uint64_t>(round) + 1);
    const int ox = static_cast<int>(seed % tile), oy = static_cast<int>((seed >> 32) % tile);
    size_t kept = 0;
    for (int ty = -oy; ty < h_; ty += tile) {
      for (int tx = -ox; tx < w_; tx += tile) {
        const int x0 = std::max(0, tx), y0 = std::max(0, ty);
        const int x1 = std::min(w_, tx + tile), y1 = std::min(h_, ty + tile);
        if (x1 <= x0 || y1 <= y0) continue;
        const int wx0 = std::max(0, x0 - p.margin), wy0 = std::max(0, y0 - p.margin);
        const int wx1 = std::min(w_, x1 + p.margin), wy1 = std::min(h_, y1 + p.margin);
        save(wx0 - 1, wy0 - 1, wx1 + 1, wy1 + 1);
        double change = 0;
        for (int i = 0; i < p.kicks; ++i) {
          const uint64_t r = mix64(seed ^ (static_cast<uint64_t>(ty + tile) << 40) ^
                                   (static_cast<uint64_t>(tx + tile) << 16) ^ static_cast<uint64_t>(i));
          const int x = x0 + static_cast<int>(r % static_cast<uint64_t>(x1 - x0));
          const int y = y0 + static_cast<int>((r >> 24) % static_cast<uint64_t>(y1 - y0));
          change += kick(x, y, (r >> 48) & 1);
        }
        for (int d = 0; d < p.descents; ++d) {
          bool moved = false;
          for (int y = wy0; y < wy1; ++y) {
            for (int x = wx0; x < wx1; ++x) {
              const float g = improve(x, y);
              change += g;
              moved |= g < 0.0f;
            }
          }
          if (!moved) break;
        }
        if (change < 0.0) {
          ++kept;
        } else {
          restore();
        }
      }
    }
    return kept;
  }

 private:
  // The best strictly improving move at (x, y) — a toggle to an adjacent level or a swap
  // with one of the 8 neighbours — applied; returns its ΔE, 0 if none. A swap where both
  // have the same level has a = 0 and ΔE = 0, so it never wins and needs no test.
  float improve(int x, int y) {
    const int k = out_.at(x, y);
    const float im = intensity_[k];
    const float cm = cpe_at(x, y);
    float best = -1e-9f;  // only a strict improvement counts
    int best_kind = -1;   // 0..7: swap with neighbour; 8: toggle down; 9: toggle up
    float best_a = 0.0f;
    if (k > 0) {
      const float a = intensity_[k - 1] - im;
      const float d = a * (2.0f * cm + a * c0_);
      if (d < best) best = d, best_kind = 8, best_a = a;
    }
    if (k < top_) {
      const float a = intensity_[k + 1] - im;
      const float d = a * (2.0f * cm + a * c0_);
      if (d < best) best = d, best_kind = 9, best_a = a;
    }
    if (x > 0 && y > 0 && x + 1 < w_ && y + 1 < h_) {
      const uint8_t* o = &out_.at(x, y);
      const float* c = &cpe_[static_cast<size_t>(y + R_) * pw_ + x + R_];
      for (int n = 0; n < 8; ++n) {
        const float a = intensity_[o[level_offset_[n]]] - im;  // pixel m gains a, neighbour loses it
        const float d = a * (2.0f * (cm - c[cpe_offset_[n]]) + a * swap_self_[n]);
        if (d < best) best = d, best_kind = n, best_a = a;
      }
    } else {
      for (int n = 0; n < 8; ++n) {
        const int nx = x + kNeighbours[n][0], ny = y + kNeighbours[n][1];
        if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
        const float a = intensity_[out_.at(nx, ny)] - im;
        const float d = a * (2.0f * (cm - cpe_at(nx, ny)) + a * swap_self_[n]);
        if (d < best) best = d, best_kind = n, best_a = a;
      }
    }
    if (best_kind < 0) return 0.0f;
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
    return best;
  }

  // Toggles (x, y) one level up (or down at the top, and the reverse); returns ΔE.
  double kick(int x, int y, bool up) {
    const int k = out_.at(x, y), top = map_.levels() - 1;
    const int nk = (up && k < top) || k == 0 ? k + 1 : k - 1;
    const float a = map_.intensity(nk) - map_.intensity(k);
    const double d = 2.0 * a * cpe_at(x, y) + static_cast<double>(a) * a * c0_;
    out_.at(x, y) = static_cast<uint8_t>(nk);
    add_change(x, y, a);
    return d;
  }

  // Keeps what a perturbation of the pixels in [x0, x1) × [y0, y1) (clipped) can change:
  // those levels, and c_pe within R of them.
  void save(int x0, int y0, int x1, int y1) {
    sx0_ = std::max(0, x0), sy0_ = std::max(0, y0), sx1_ = std::min(w_, x1), sy1_ = std::min(h_, y1);
    const int cw = sx1_ - sx0_ + 2 * R_;
    saved_levels_.clear();
    saved_cpe_.clear();
    for (int y = sy0_; y < sy1_; ++y) {
      saved_levels_.insert(saved_levels_.end(), out_.row(y) + sx0_, out_.row(y) + sx1_);
    }
    for (int y = sy0_; y < sy1_ + 2 * R_; ++y) {
      const float* row = &cpe_[static_cast<size_t>(y) * pw_ + sx0_];
      saved_cpe_.insert(saved_cpe_.end(), row, row + cw);
    }
  }
  void restore() {
    const int lw = sx1_ - sx0_, cw = lw + 2 * R_;
    for (int y = sy0_; y < sy1_; ++y) {
      std::copy_n(&saved_levels_[static_cast<size_t>(y - sy0_) * lw], lw, out_.row(y) + sx0_);
    }
    for (int y = sy0_; y < sy1_ + 2 * R_; ++y) {
      std::copy_n(&saved_cpe_[static_cast<size_t>(y - sy0_) * cw], cw, &cpe_[static_cast<size_t>(y) * pw_ + sx0_]);
    }
  }

  float error_at(int x, int y) const {
    return map_.intensity(out_.at(x, y)) - target_[static_cast<size_t>(y) * w_ + x];
  }
  float cpe_at(int x, int y) const { return cpe_[static_cast<size_t>(y + R_) * pw_ + x + R_]; }
  float cpp_at(int dx, int dy) const { return cpp_[static_cast<size_t>(dy + R_) * kw_ + dx + R_]; }
  void add_change(int x, int y, float a) {
    add_scaled_rows(&cpe_[static_cast<size_t>(y) * pw_ + x], pw_, cpp_.data(), kw_, side_, blocks_, a);
  }

  const std::vector<float>& target_;
  LevelFrame& out_;
  const LevelMap& map_;
  const int w_, h_;
  std::vector<float> cpp_, cpe_;  // c_pp rows kw_ wide (zero-padded), c_pe rows pw_ wide
  int R_ = 0, side_ = 0, blocks_ = 0, kw_ = 0, pw_ = 0;
  float c0_ = 0;
  // Per neighbour n of kNeighbours: 2·(c_pp(0) − c_pp(n)), the swap's own term, and its
  // offset in the levels and in c_pe.
  float swap_self_[8] = {};
  int level_offset_[8] = {}, cpe_offset_[8] = {};
  std::vector<float> intensity_;  // the levels' intensities, by level
  int top_ = 0;                   // the highest level
  // What restore() puts back: levels of [sx0_, sx1_) × [sy0_, sy1_), c_pe R beyond them.
  int sx0_ = 0, sy0_ = 0, sx1_ = 0, sy1_ = 0;
  std::vector<uint8_t> saved_levels_;
  std::vector<float> saved_cpe_;
};

}  // namespace

LevelFrame direct_binary_search(const Frame<float>& linear, const LevelTable& levels, const DbsOptions& o,
                                DbsStats* stats) {
  const auto start = Clock::now();
  const DbsPerturbation& p = o.perturbation;
  if (p.rounds < 0 || p.tile < 1 || p.tile > 4096 || p.kicks < 0 || p.kicks > p.tile * p.tile || p.descents < 0 ||
      p.margin < 0 || p.margin > 64) {
    throw Error(ErrorCode::kInvalidInput,
                "DBS perturbation: rounds " + std::to_string(p.rounds) + ", tile " + std::to_string(p.tile) +
                    ", kicks " + std::to_string(p.kicks) + ", descents " + std::to_string(p.descents) + ", margin " +
                    std::to_string(p.margin) +
                    " is outside rounds >= 0, tile in [1, 4096], kicks in [0, tile^2], descents >= 0, margin in [0, 64]");
  }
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
  auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); };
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
    bool out_of_time = false;
    for (int pass = 0; pass < o.max_passes; ++pass) {
      const size_t changes = search.pass();
      if (stats) {
        ++stats->passes;
        if (warmup) ++stats->warmup_passes;
        stats->changes.push_back(changes);
        stats->error.push_back(search.error());
      }
      out_of_time = o.budget_ms > 0 && elapsed_ms() >= stage_budget;
      if (out_of_time) break;
      if (changes < o.stop_fraction * static_cast<double>(w) * h) break;
    }
    if (warmup || out_of_time) continue;
    for (int round = 0; round < o.perturbation.rounds; ++round) {
      const size_t kept = search.perturb_round(o.perturbation, round);
      if (stats) {
        stats->perturbations_kept.push_back(kept);
        stats->error.push_back(search.error());
      }
      if (o.budget_ms > 0 && elapsed_ms() >= stage_budget) break;
    }
  }
  return out;
}

}  // namespace phosphor::quantize
