#include "host/quantize/error_diffusion.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <thread>

#include "driver/error.h"

namespace phosphor::quantize {

namespace {

constexpr int32_t kOne = 1 << 16;  // intensity 1.0 in 16.16 fixed point
constexpr int kWeightShift = 10;   // weights in 1/1024
constexpr int kPad = 2;            // error buffers reach two pixels past either edge
constexpr int kMaxTaps = 12;
constexpr int kChunk = 64;         // wavefront granularity, pixels

struct Kernel {
  int count;
  std::array<DiffusionTap, kMaxTaps> taps;  // taps[0] is (1, 0): it takes the rounding remainder
  int divisor;
  int rows;  // rows touched, the current one included
  int sum;   // total weight

  // How far right of pixel q in the row above the last pixel that sends error to q lies:
  // the largest -dx among taps below the current row. Row y may take pixel q once row
  // y-1 has finished q + reach.
  constexpr int reach() const {
    int r = 0;
    for (int t = 0; t < count; ++t) {
      if (taps[t].dy > 0 && -taps[t].dx > r) r = -taps[t].dx;
    }
    return r;
  }

  constexpr int weight(int t) const {
    return (taps[t].weight * (1 << kWeightShift) + divisor / 2) / divisor;
  }
  constexpr int total() const { return (sum * (1 << kWeightShift) + divisor / 2) / divisor; }
};

// Weights as published; see error_diffusion.h for the sources.
constexpr Kernel kFloydSteinberg{4, {{{1, 0, 7}, {-1, 1, 3}, {0, 1, 5}, {1, 1, 1}}}, 16, 2, 16};
constexpr Kernel kJarvis{12,
                         {{{1, 0, 7}, {2, 0, 5}, {-2, 1, 3}, {-1, 1, 5}, {0, 1, 7}, {1, 1, 5},
                           {2, 1, 3}, {-2, 2, 1}, {-1, 2, 3}, {0, 2, 5}, {1, 2, 3}, {2, 2, 1}}},
                         48, 3, 48};
constexpr Kernel kStucki{12,
                         {{{1, 0, 8}, {2, 0, 4}, {-2, 1, 2}, {-1, 1, 4}, {0, 1, 8}, {1, 1, 4},
                           {2, 1, 2}, {-2, 2, 1}, {-1, 2, 2}, {0, 2, 4}, {1, 2, 2}, {2, 2, 1}}},
                         42, 3, 42};
constexpr Kernel kBurkes{7, {{{1, 0, 8}, {2, 0, 4}, {-2, 1, 2}, {-1, 1, 4}, {0, 1, 8}, {1, 1, 4}, {2, 1, 2}}},
                         32, 2, 32};
constexpr Kernel kSierra3{10,
                          {{{1, 0, 5}, {2, 0, 3}, {-2, 1, 2}, {-1, 1, 4}, {0, 1, 5}, {1, 1, 4}, {2, 1, 2},
                            {-1, 2, 2}, {0, 2, 3}, {1, 2, 2}}},
                          32, 3, 32};
constexpr Kernel kSierra2{7, {{{1, 0, 4}, {2, 0, 3}, {-2, 1, 1}, {-1, 1, 2}, {0, 1, 3}, {1, 1, 2}, {2, 1, 1}}},
                          16, 2, 16};
constexpr Kernel kSierraLite{3, {{{1, 0, 2}, {-1, 1, 1}, {0, 1, 1}}}, 4, 2, 4};
constexpr Kernel kAtkinson{6, {{{1, 0, 1}, {2, 0, 1}, {-1, 1, 1}, {0, 1, 1}, {1, 1, 1}, {0, 2, 1}}}, 8, 3, 6};

const Kernel& kernel_of(DiffusionKernel k) {
  switch (k) {
    case DiffusionKernel::kFloydSteinberg: return kFloydSteinberg;
    case DiffusionKernel::kJarvisJudiceNinke: return kJarvis;
    case DiffusionKernel::kStucki: return kStucki;
    case DiffusionKernel::kBurkes: return kBurkes;
    case DiffusionKernel::kSierra3: return kSierra3;
    case DiffusionKernel::kSierra2: return kSierra2;
    case DiffusionKernel::kSierraLite: return kSierraLite;
    case DiffusionKernel::kAtkinson: return kAtkinson;
  }
  throw Error(ErrorCode::kInternal, "unknown diffusion kernel");
}

const char* kernel_name(DiffusionKernel k) {
  switch (k) {
    case DiffusionKernel::kFloydSteinberg: return "Floyd-Steinberg";
    case DiffusionKernel::kJarvisJudiceNinke: return "Jarvis-Judice-Ninke";
    case DiffusionKernel::kStucki: return "Stucki";
    case DiffusionKernel::kBurkes: return "Burkes";
    case DiffusionKernel::kSierra3: return "Sierra-3";
    case DiffusionKernel::kSierra2: return "Sierra-2";
    case DiffusionKernel::kSierraLite: return "Sierra-Lite";
    case DiffusionKernel::kAtkinson: return "Atkinson";
  }
  return "unknown";
}

// The display's levels in fixed point, with the nearest-level decision as a table.
struct FixedLevels {
  explicit FixedLevels(const LevelTable& t) {
    const int count = t.levels();
    intensity.resize(count);
    for (int k = 0; k < count; ++k) intensity[k] = static_cast<int32_t>(std::lround(t[k] * kOne));
    lo = intensity.front();
    hi = intensity.back();
    mid = (intensity[0] + intensity[1] + 1) / 2;
    nearest.resize(kOne + 1);
    int k = 0;
    for (int32_t u = 0; u <= kOne; ++u) {
      // Midpoint rule in linear light: u at or above the midpoint takes the upper level,
      // except between levels closer than 2^-16 (one fixed-point value, e.g. I_0 and I_1
      // of a γ = 2.2, 256-level table), where only u above it does, so that an input at
      // that value keeps the lower level and black stays level 0 (tests/stability).
      while (k + 1 < count) {
        const int64_t twice = 2 * static_cast<int64_t>(u), sum = static_cast<int64_t>(intensity[k]) + intensity[k + 1];
        if (twice > sum || (twice == sum && intensity[k + 1] > intensity[k])) ++k;
        else break;
      }
      nearest[u] = static_cast<uint8_t>(k);
    }
  }
  std::vector<int32_t> intensity;
  int32_t lo = 0, hi = kOne, mid = kOne / 2;
  std::vector<uint8_t> nearest;  // index: u clamped to [0, kOne]
};

struct RowBuffers {
  const int32_t* in1;  // errors passed down to this row from the row above
  const int32_t* in2;  // … and from two rows above
  int32_t* out1;       // this row's errors for the row below
  int32_t* out2;       // … and for two rows below
};

// Progress of every row, for the wavefront: progress[y] = pixels of row y finished.
class Wavefront {
 public:
  explicit Wavefront(int rows) : progress_(rows) {}
  void publish(int y, int done) { progress_[y].store(done, std::memory_order_release); }
  void wait(int y, int needed) {
    int spins = 0;
    while (progress_[y].load(std::memory_order_acquire) < needed) {
      if (++spins > 64) std::this_thread::yield();
    }
  }

 private:
  std::vector<std::atomic<int>> progress_;
};

// Error headed past the left or right edge goes to the nearest pixel of the row it was
// headed for, so no error is lost sideways and a narrow image keeps its mean too.
void fold_left(int32_t* row) {
  row[kPad] += row[kPad - 1] + row[kPad - 2];
  row[kPad - 1] = row[kPad - 2] = 0;
}
void fold_right(int32_t* row, int w) {
  row[w + kPad - 1] += row[w + kPad] + row[w + kPad + 1];
  row[w + kPad] = row[w + kPad + 1] = 0;
}

template <const Kernel& K, bool kBilevel, bool kWave>
void diffuse_row(const float* src, uint8_t* dst, int32_t* value, int w, int y, int dir,
                 const RowBuffers& b, const FixedLevels& L, Wavefront* wave) {
  const float lo = static_cast<float>(L.lo) / kOne, hi = static_cast<float>(L.hi) / kOne;
  for (int x = 0; x < w; ++x) {
    const float v = std::clamp(src[x], lo, hi);
    value[x] = static_cast<int32_t>(v * kOne + 0.5f);
  }
  std::fill(b.out1, b.out1 + w + 2 * kPad, 0);
  if constexpr (K.rows == 3) std::fill(b.out2, b.out2 + w + 2 * kPad, 0);
  int32_t carry1 = 0, carry2 = 0;
  for (int p = 0; p < w; ++p) {
    if constexpr (kWave) {
      if (p % kChunk == 0) {
        if (p > 0 && p == kChunk) {
          fold_left(b.out1);
          if constexpr (K.rows == 3) fold_left(b.out2);
        }
        wave->publish(y, p);
        if (y > 0) wave->wait(y - 1, std::min(w, p + kChunk + K.reach()));
      }
    }
    const int x = dir > 0 ? p : w - 1 - p;
    int32_t u = value[x] + carry1 + b.in1[x + kPad];
    if constexpr (K.rows == 3) u += b.in2[x + kPad];
    int level;
    if constexpr (kBilevel) {
      level = u >= L.mid ? 1 : 0;
    } else {
      level = L.nearest[std::clamp(u, 0, kOne)];
    }
    dst[x] = static_cast<uint8_t>(level);
    const int32_t e = u - L.intensity[level];
    std::array<int32_t, kMaxTaps> share{};
    int32_t given = 0;
#pragma GCC unroll 12
    for (int t = 1; t < K.count; ++t) {
      share[t] = (e * K.weight(t)) >> kWeightShift;
      given += share[t];
    }
    // The remainder goes to the right neighbour, so fixed-point rounding loses nothing.
    share[0] = (K.sum == K.divisor ? e : (e * K.total()) >> kWeightShift) - given;
    carry1 = carry2;
    carry2 = 0;
#pragma GCC unroll 12
    for (int t = 0; t < K.count; ++t) {
      const DiffusionTap& tap = K.taps[t];
      if (tap.dy == 0) {
        if (tap.dx == 1) carry1 += share[t];
        else carry2 += share[t];
      } else if (tap.dy == 1) {
        b.out1[x + tap.dx * dir + kPad] += share[t];
      } else {
        b.out2[x + tap.dx * dir + kPad] += share[t];
      }
    }
  }
  // The same-row error that ran past the end goes down to the last pixel's neighbour below.
  b.out1[(dir > 0 ? w - 1 : 0) + kPad] += carry1 + carry2;
  if (!kWave || w <= kChunk) {
    fold_left(b.out1);
    if constexpr (K.rows == 3) fold_left(b.out2);
  }
  fold_right(b.out1, w);
  if constexpr (K.rows == 3) fold_right(b.out2, w);
  if constexpr (kWave) wave->publish(y, w);
}

template <const Kernel& K, bool kBilevel>
LevelFrame diffuse(const Frame<float>& linear, const FixedLevels& L, Scan scan, int threads) {
  const int w = linear.width(), h = linear.height();
  LevelFrame out(w, h, 1);
  if (w == 0 || h == 0) return out;
  if (scan == Scan::kSerpentine) threads = 1;
  threads = std::clamp(threads, 1, std::min(h, 64));
  // Ring of per-row outgoing buffers. Row s writes only its own; a slot is reused by row
  // s + R only after every row that reads it has finished (see the wavefront notes).
  const int ring = threads + 3;
  const size_t stride = static_cast<size_t>(w) + 2 * kPad;
  std::vector<int32_t> buffers(static_cast<size_t>(ring) * 2 * stride, 0);
  const std::vector<int32_t> zeros(stride, 0);
  auto slot = [&](int row, int d) { return buffers.data() + (static_cast<size_t>(row % ring) * 2 + d) * stride; };
  auto rows_of = [&](int y) {
    RowBuffers b;
    b.in1 = y >= 1 ? slot(y - 1, 0) : zeros.data();
    b.in2 = y >= 2 ? slot(y - 2, 1) : zeros.data();
    b.out1 = slot(y, 0);
    b.out2 = slot(y, 1);
    return b;
  };
  if (threads == 1) {
    std::vector<int32_t> value(w);
    for (int y = 0; y < h; ++y) {
      const int dir = (scan == Scan::kSerpentine && (y & 1)) ? -1 : 1;
      diffuse_row<K, kBilevel, false>(linear.row(y), out.row(y), value.data(), w, y, dir, rows_of(y), L, nullptr);
    }
    return out;
  }
  Wavefront wave(h);
  auto worker = [&](int first) {
    std::vector<int32_t> value(w);
    for (int y = first; y < h; y += threads) {
      diffuse_row<K, kBilevel, true>(linear.row(y), out.row(y), value.data(), w, y, 1, rows_of(y), L, &wave);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  return out;
}

template <const Kernel& K>
LevelFrame dispatch_levels(const Frame<float>& linear, const LevelTable& levels, const DiffusionOptions& o) {
  const FixedLevels L(levels);
  if (levels.levels() == 2) return diffuse<K, true>(linear, L, o.scan, o.threads);
  return diffuse<K, false>(linear, L, o.scan, o.threads);
}

}  // namespace

KernelInfo kernel_info(DiffusionKernel kernel) {
  const Kernel& k = kernel_of(kernel);
  KernelInfo info{kernel_name(kernel), {}, k.divisor, k.sum == k.divisor};
  for (int t = 0; t < k.count; ++t) info.taps.push_back(k.taps[t]);
  return info;
}

LevelFrame error_diffusion(const Frame<float>& linear, const LevelTable& levels, const DiffusionOptions& o) {
  switch (o.kernel) {
    case DiffusionKernel::kFloydSteinberg: return dispatch_levels<kFloydSteinberg>(linear, levels, o);
    case DiffusionKernel::kJarvisJudiceNinke: return dispatch_levels<kJarvis>(linear, levels, o);
    case DiffusionKernel::kStucki: return dispatch_levels<kStucki>(linear, levels, o);
    case DiffusionKernel::kBurkes: return dispatch_levels<kBurkes>(linear, levels, o);
    case DiffusionKernel::kSierra3: return dispatch_levels<kSierra3>(linear, levels, o);
    case DiffusionKernel::kSierra2: return dispatch_levels<kSierra2>(linear, levels, o);
    case DiffusionKernel::kSierraLite: return dispatch_levels<kSierraLite>(linear, levels, o);
    case DiffusionKernel::kAtkinson: return dispatch_levels<kAtkinson>(linear, levels, o);
  }
  throw Error(ErrorCode::kInternal, "unknown diffusion kernel");
}

}  // namespace phosphor::quantize
