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
// c_pp's rows are zero-padded to a multiple of it, so the update has no scalar tail, and
// by one more block on each side, so an update may start a block early or end one late.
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
    cpp_pitch_ = kBlock + kw_ + kBlock;
    cpp_.assign(static_cast<size_t>(cpp_pitch_) * side_, 0.0f);
    for (int dy = -R_; dy <= R_; ++dy) {
      for (int dx = -R_; dx <= R_; ++dx) {
        double acc = 0;
        for (int y = std::max(-p.radius, -p.radius - dy); y <= std::min(p.radius, p.radius - dy); ++y) {
          for (int x = std::max(-p.radius, -p.radius - dx); x <= std::min(p.radius, p.radius - dx); ++x) {
            acc += static_cast<double>(p.at(x, y)) * p.at(x + dx, y + dy);
          }
        }
        cpp_[static_cast<size_t>(dy + R_) * cpp_pitch_ + kBlock + dx + R_] = static_cast<float>(acc);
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
    const FrameView frame{*this};
    size_t changes = 0;
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) changes += improve(frame, x, y) < 0.0f;
    }
    return changes;
  }

  // Iterated local search, one round over the image in tiles (the grid offset by `round`):
  // in each tile toggle `kicks` pixels chosen by a counter-based hash, let the search
  // re-descend over the tile and a margin, and keep the result only if the exact change
  // of E (the sum of the moves' own changes) is negative; otherwise undo it. Returns the
  // number of tiles kept.
  //
  // A trial runs on a copy of what it can read or change — the levels and c_pe of the
  // window and the pixel ring around it (swaps reach one pixel out) — so each move costs an
  // update of that copy alone, and a rejected trial (most of them) costs nothing to undo.
  // A kept trial replays its moves onto the frame's c_pe in the same order, so c_pe ends
  // as if the moves had been made there, to the bit.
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
        begin_trial(wx0 - 1, wy0 - 1, wx1 + 1, wy1 + 1);
        const TrialView trial{*this};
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
              const float g = improve(trial, x, y);
              change += g;
              moved |= g < 0.0f;
            }
          }
          if (!moved) break;
        }
        if (change < 0.0) {
          commit_trial();
          ++kept;
        }
      }
    }
    return kept;
  }

 private:
  // Where improve() reads and changes levels and c_pe: the frame itself (the stages'
  // passes) or a perturbation's trial copy. Both give a pixel's level and c_pe by its
  // frame coordinates, and each neighbour's as an offset from them.
  struct FrameView {
    Search& s;
    uint8_t* level(int x, int y) const { return &s.out_.at(x, y); }
    float* cpe(int x, int y) const { return &s.cpe_[static_cast<size_t>(y + s.R_) * s.pw_ + x + s.R_]; }
    const int* level_offsets() const { return s.level_offset_; }
    const int* cpe_offsets() const { return s.cpe_offset_; }
    void add(int x, int y, float a) const { s.add_change(x, y, a); }
  };
  struct TrialView {
    Search& s;
    size_t index(int x, int y) const { return static_cast<size_t>(y - s.ty0_) * s.tpitch_ + (x - s.tx0_); }
    uint8_t* level(int x, int y) const { return &s.trial_levels_[index(x, y)]; }
    float* cpe(int x, int y) const { return &s.trial_cpe_[index(x, y)]; }
    const int* level_offsets() const { return s.trial_offset_; }
    const int* cpe_offsets() const { return s.trial_offset_; }
    void add(int x, int y, float a) const { s.add_trial_change(x, y, a); }
  };

  // The best strictly improving move at (x, y) — a toggle to an adjacent level or a swap
  // with one of the 8 neighbours — applied; returns its ΔE, 0 if none. A swap where both
  // have the same level has a = 0 and ΔE = 0, so it never wins and needs no test.
  template <class View>
  float improve(const View& v, int x, int y) {
    uint8_t* const o = v.level(x, y);
    const float* const c = v.cpe(x, y);
    const int k = *o;
    const float im = intensity_[k];
    const float cm = *c;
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
      const int* lo = v.level_offsets();
      const int* co = v.cpe_offsets();
      for (int n = 0; n < 8; ++n) {
        const float a = intensity_[o[lo[n]]] - im;  // pixel m gains a, neighbour loses it
        const float d = a * (2.0f * (cm - c[co[n]]) + a * swap_self_[n]);
        if (d < best) best = d, best_kind = n, best_a = a;
      }
    } else {
      for (int n = 0; n < 8; ++n) {
        const int nx = x + kNeighbours[n][0], ny = y + kNeighbours[n][1];
        if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) continue;
        const float a = intensity_[*v.level(nx, ny)] - im;
        const float d = a * (2.0f * (cm - *v.cpe(nx, ny)) + a * swap_self_[n]);
        if (d < best) best = d, best_kind = n, best_a = a;
      }
    }
    if (best_kind < 0) return 0.0f;
    if (best_kind >= 8) {
      *o = static_cast<uint8_t>(best_kind == 8 ? k - 1 : k + 1);
      v.add(x, y, best_a);
    } else {
      const int nx = x + kNeighbours[best_kind][0], ny = y + kNeighbours[best_kind][1];
      uint8_t* const neighbour = v.level(nx, ny);
      *o = *neighbour;
      *neighbour = static_cast<uint8_t>(k);
      v.add(x, y, best_a);
      v.add(nx, ny, -best_a);
    }
    return best;
  }

  // In the trial: toggles (x, y) one level up (or down at the top, and the reverse);
  // returns ΔE.
  double kick(int x, int y, bool up) {
    const TrialView trial{*this};
    uint8_t* const level = trial.level(x, y);
    const int k = *level, top = map_.levels() - 1;
    const int nk = (up && k < top) || k == 0 ? k + 1 : k - 1;
    const float a = map_.intensity(nk) - map_.intensity(k);
    const double d = 2.0 * a * *trial.cpe(x, y) + static_cast<double>(a) * a * c0_;
    *level = static_cast<uint8_t>(nk);
    add_trial_change(x, y, a);
    return d;
  }

  // Copies the levels and c_pe of the pixels [x0, x1) × [y0, y1) (clipped to the frame)
  // into the trial.
  void begin_trial(int x0, int y0, int x1, int y1) {
    tx0_ = std::max(0, x0), ty0_ = std::max(0, y0), tx1_ = std::min(w_, x1), ty1_ = std::min(h_, y1);
    tpitch_ = (tx1_ - tx0_ + kBlock - 1) / kBlock * kBlock;
    trial_levels_.resize(static_cast<size_t>(tpitch_) * (ty1_ - ty0_));
    trial_cpe_.resize(trial_levels_.size());
    for (int y = ty0_; y < ty1_; ++y) {
      const size_t row = static_cast<size_t>(y - ty0_) * tpitch_;
      std::copy_n(out_.row(y) + tx0_, tx1_ - tx0_, &trial_levels_[row]);
      std::copy_n(&cpe_[static_cast<size_t>(y + R_) * pw_ + tx0_ + R_], tx1_ - tx0_, &trial_cpe_[row]);
    }
    for (int n = 0; n < 8; ++n) trial_offset_[n] = kNeighbours[n][1] * tpitch_ + kNeighbours[n][0];
    moves_.clear();
  }
  // Over the trial's rows within c_pp's reach and its blocks that overlap it: the same
  // products and sums, element by element, as add_change() makes on the frame's c_pe
  // (elements beyond the reach add a · 0).
  void add_trial_change(int x, int y, float a) {
    const int v0 = std::max(ty0_, y - R_), v1 = std::min(ty1_, y + R_ + 1);
    const int b0 = (std::max(tx0_, x - R_) - tx0_) / kBlock;
    const int b1 = (std::min(tx1_, x + R_ + 1) - tx0_ + kBlock - 1) / kBlock;
    const int column = tx0_ + b0 * kBlock - x + R_;  // c_pp's, at least −(kBlock − 1)
    add_scaled_rows(&trial_cpe_[static_cast<size_t>(v0 - ty0_) * tpitch_ + b0 * kBlock], tpitch_,
                    &cpp_[static_cast<size_t>(v0 - y + R_) * cpp_pitch_ + kBlock + column], cpp_pitch_, v1 - v0,
                    b1 - b0, a);
    moves_.push_back({x, y, a});
  }
  void commit_trial() {
    for (int y = ty0_; y < ty1_; ++y) {
      std::copy_n(&trial_levels_[static_cast<size_t>(y - ty0_) * tpitch_], tx1_ - tx0_, out_.row(y) + tx0_);
    }
    for (const Move& m : moves_) add_change(m.x, m.y, m.a);
  }

  float error_at(int x, int y) const {
    return map_.intensity(out_.at(x, y)) - target_[static_cast<size_t>(y) * w_ + x];
  }
  float cpe_at(int x, int y) const { return cpe_[static_cast<size_t>(y + R_) * pw_ + x + R_]; }
  float cpp_at(int dx, int dy) const { return cpp_[static_cast<size_t>(dy + R_) * cpp_pitch_ + kBlock + dx + R_]; }
  void add_change(int x, int y, float a) {
    add_scaled_rows(&cpe_[static_cast<size_t>(y) * pw_ + x], pw_, &cpp_[kBlock], cpp_pitch_, side_, blocks_, a);
  }

  const std::vector<float>& target_;
  LevelFrame& out_;
  const LevelMap& map_;
  const int w_, h_;
  // c_pp: rows cpp_pitch_ wide, one zero block, kw_ values (side_ and zeros), one zero
  // block; c_pe: rows pw_ wide.
  std::vector<float> cpp_, cpe_;
  int R_ = 0, side_ = 0, blocks_ = 0, kw_ = 0, cpp_pitch_ = 0, pw_ = 0;
  float c0_ = 0;
  // Per neighbour n of kNeighbours: 2·(c_pp(0) − c_pp(n)), the swap's own term, and its
  // offset in the levels and in c_pe.
  float swap_self_[8] = {};
  int level_offset_[8] = {}, cpe_offset_[8] = {};
  std::vector<float> intensity_;  // the levels' intensities, by level
  int top_ = 0;                   // the highest level
  // The trial: levels and c_pe of [tx0_, tx1_) × [ty0_, ty1_), rows tpitch_ wide (whole
  // blocks, the columns past tx1_ unused); each
  // neighbour's offset in them; the moves made, in order, as (pixel, intensity change).
  int tx0_ = 0, ty0_ = 0, tx1_ = 0, ty1_ = 0, tpitch_ = 0;
  std::vector<uint8_t> trial_levels_;
  std::vector<float> trial_cpe_;
  int trial_offset_[8] = {};
  struct Move {
    int x, y;
    float a;
  };
  std::vector<Move> moves_;
};

}  // namespace

LevelFrame direct_binary_search(const Frame<float>& linear, const LevelTable& levels, const DbsOptions& o,
                                DbsStats* stats) {
  const auto start = Clock::now();
  const DbsPerturbation& p = o.perturbation;
  if (p.rounds < 0 || p.rounds > kMaxDbsRounds || p.tile < 1 || p.tile > 4096 || p.kicks < 0 ||
      p.kicks > p.tile * p.tile || p.descents < 0 || p.margin < 0 || p.margin > 64) {
    throw Error(ErrorCode::kInvalidInput,
                "DBS perturbation: rounds " + std::to_string(p.rounds) + ", tile " + std::to_string(p.tile) +
                    ", kicks " + std::to_string(p.kicks) + ", descents " + std::to_string(p.descents) + ", margin " +
                    std::to_string(p.margin) +
                    " is outside rounds in [0, " + std::to_string(kMaxDbsRounds) +
                    "], tile in [1, 4096], kicks in [0, tile^2], descents >= 0, margin in [0, 64]");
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
