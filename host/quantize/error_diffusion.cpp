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
// Wavefront granularity: a thread publishes its progress, and waits for the row above,
// once per chunk. With 64 pixels two threads were slower than one, even on an idle
// machine; a quarter of the row, at most 1024 pixels, keeps the threads far enough
// apart to gain (figures in docs/quantize.md, "Threads").
int wavefront_chunk(int w) { return std::clamp(w / 4, 64, 1024); }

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

// The display's levels in fixed point and where the nearest-level decision changes.
struct FixedLevels {
  explicit FixedLevels(const LevelTable& t) {
    const int count = t.levels();
    intensity.resize(count);
    for (int k = 0; k < count; ++k) intensity[k] = static_cast<int32_t>(std::lround(t[k] * kOne));
    lo = intensity.front();
    hi = intensity.back();
    // Midpoint rule in linear light: u at or above the midpoint takes the upper level,
    // except between levels closer than 2^-16 (one fixed-point value, e.g. I_0 and I_1
    // of a γ = 2.2, 256-level table), where only u above it does, so that an input at
    // that value keeps the lower level and black stays level 0 (tests/stability). The
    // thresholds never decrease with k, so the nearest level of u is the number of
    // thresholds at or below it.
    for (int k = 1; k < count; ++k) {
      const int64_t sum = static_cast<int64_t>(intensity[k - 1]) + intensity[k];
      upper.push_back(static_cast<int32_t>(intensity[k] > intensity[k - 1] ? (sum + 1) / 2 : sum / 2 + 1));
    }
  }
  std::vector<int32_t> intensity;
  std::vector<int32_t> upper;  // upper[k-1]: the smallest u that takes level k or above
  int32_t lo = 0, hi = kOne;
};

// Nearest-level decisions. Each returns the level of u saturated to [0, 1] and sets
// e = u - I_level. The decision sits on the pixel-to-pixel dependency chain of error
// diffusion, so the small cases avoid a table load.
//
// Two levels: one compare against the midpoint and a mask, no branch (a dither's
// decisions are as unpredictable as a branch can get).
struct TwoLevels {
  explicit TwoLevels(const FixedLevels& L)
      : mid((L.intensity[0] + L.intensity[1] + 1) / 2), lo(L.intensity[0]), step(L.intensity[1] - L.intensity[0]) {}
  int decide(int32_t u, int32_t& e) const {
    const int32_t up = u >= mid;
    e = u - lo - (-up & step);
    return up;
  }
  int32_t mid, lo, step;
};

// Up to kN levels (four: beyond, the compares cost more than a table load): the level
// is the number of thresholds at or below u, compared all at once. Saturating u to
// [0, 1] first would change nothing but thresholds outside (0, 1], which become
// INT32_MIN (always passed) and INT32_MAX (never).
template <int kN>
struct FewLevels {
  explicit FewLevels(const FixedLevels& L) {
    threshold.fill(INT32_MAX);
    intensity.fill(0);
    std::copy(L.intensity.begin(), L.intensity.end(), intensity.begin());
    for (size_t k = 0; k < L.upper.size(); ++k) {
      threshold[k] = L.upper[k] <= 0 ? INT32_MIN : L.upper[k] > kOne ? INT32_MAX : L.upper[k];
    }
  }
  int decide(int32_t u, int32_t& e) const {
    int k = 0;
#pragma GCC unroll 16
    for (int i = 0; i < kN - 1; ++i) k += u >= threshold[i];
    e = u - intensity[k];
    return k;
  }
  std::array<int32_t, kN - 1> threshold;
  std::array<int32_t, kN> intensity;
};

// Any number of levels: a table over every u in [0, 1].
struct ManyLevels {
  explicit ManyLevels(const FixedLevels& L) : nearest(kOne + 1), intensity(L.intensity.data()) {
    size_t k = 0;
    for (int32_t u = 0; u <= kOne; ++u) {
      while (k < L.upper.size() && u >= L.upper[k]) ++k;
      nearest[u] = static_cast<uint8_t>(k);
    }
  }
  int decide(int32_t u, int32_t& e) const {
    const int k = nearest[std::clamp(u, 0, kOne)];
    e = u - intensity[k];
    return k;
  }
  std::vector<uint8_t> nearest;
  const int32_t* intensity;
};

// Progress of every row, for the wavefront: progress[y] = pixels of row y finished. One
// cache line per row, so that a row publishing does not evict the line its neighbour polls.
class Wavefront {
 public:
  explicit Wavefront(int rows) : progress_(rows) {}
  void publish(int y, int done) { progress_[y].value.store(done, std::memory_order_release); }
  void wait(int y, int needed) {
    int spins = 0;
    while (progress_[y].value.load(std::memory_order_acquire) < needed) {
      if (++spins > 64) std::this_thread::yield();
    }
  }

 private:
  struct alignas(64) Counter {
    std::atomic<int> value{0};
  };
  std::vector<Counter> progress_;
};

// Error headed past the left or right edge goes to the nearest pixel of the row it was
// headed for, so no error is lost sideways and a narrow image keeps its mean too.
// `row` points at pixel 0; the buffers reach kPad pixels past either edge.
void fold_left(int32_t* row) {
  row[0] += row[-1] + row[-2];
  row[-1] = row[-2] = 0;
}
void fold_right(int32_t* row, int w) {
  row[w - 1] += row[w] + row[w + 1];
  row[w] = row[w + 1] = 0;
}

// One row being diffused. Buffer pointers point at pixel 0 of padded error rows.
struct Lane {
  const int32_t* pre;  // fixed-point input plus the errors that were final before the row began
  const int32_t* in1;  // errors from the row above, read as they become final
  const int32_t* in2;  // … and from two rows above
  int32_t* out1;       // this row's errors for the row below
  int32_t* out2;       // … and for two rows below
  uint8_t* dst;
  int32_t carry1 = 0, carry2 = 0;  // errors for the next two pixels of this row
};

// Everything the rows of one image share.
struct Image {
  const Frame<float>& src;
  LevelFrame& dst;
  int w, h;
  float lo, hi;  // I_0 and I_{L-1} as floats, to saturate the input
  int32_t* buffers;
  size_t stride;  // of one padded error row
  int ring;       // rows of buffers in the ring
  const int32_t* zeros;
  Wavefront* wave;
  int chunk;  // wavefront_chunk(w)

  // Row y's outgoing errors: d = 0 for the row below, 1 for two rows below.
  int32_t* slot(int y, int d) const {
    return buffers + (static_cast<size_t>(y % ring) * 2 + d) * stride + kPad;
  }
};

// Pixel x of a row: the nearest level of its value plus the errors owed to it, and the
// new error split among the kernel's taps. dx of a tap is in scan direction kDir.
template <const Kernel& K, int kDir, class Decide>
inline __attribute__((always_inline)) void diffuse_pixel(int32_t u, int x, const Decide& d, Lane& lane) {
  int32_t e;
  lane.dst[x] = static_cast<uint8_t>(d.decide(u, e));
  std::array<int32_t, kMaxTaps> share{};
  int32_t given = 0;
#pragma GCC unroll 12
  for (int t = 1; t < K.count; ++t) {
    share[t] = (e * K.weight(t)) >> kWeightShift;
    given += share[t];
  }
  // The remainder goes to the right neighbour, so fixed-point rounding loses nothing.
  share[0] = (K.sum == K.divisor ? e : (e * K.total()) >> kWeightShift) - given;
  lane.carry1 = lane.carry2;
  lane.carry2 = 0;
#pragma GCC unroll 12
  for (int t = 0; t < K.count; ++t) {
    const DiffusionTap& tap = K.taps[t];
    if (tap.dy == 0) {
      if (tap.dx == 1) lane.carry1 += share[t];
      else lane.carry2 += share[t];
    } else if (tap.dy == 1) {
      lane.out1[x + tap.dx * kDir] += share[t];
    } else {
      lane.out2[x + tap.dx * kDir] += share[t];
    }
  }
}

// Rows y0 … y0+kRows-1 in one pass, each kLag pixels behind the one above: the pixel
// chains of different rows are independent, so the core overlaps them, where one row
// alone waits on its own carry from pixel to pixel. Row r takes pixel p at tick
// t = p + r·kLag; by then the row above has finished p + reach, the last pixel that
// sends error to p. With kThreaded the first row also follows row y0-1 on another thread
// through the wavefront counters, a chunk at a time. The arithmetic per pixel is the
// same whatever kRows, kThreaded or the thread count, so the output is too.
template <const Kernel& K, class Decide, int kRows, int kDir, bool kThreaded>
void diffuse_rows(const Image& im, const Decide& d, int y0, int32_t* pre) {
  constexpr int kReach = K.reach();
  constexpr int kLag = kReach + 1;
  const int w = im.w;
  std::array<Lane, kRows> lanes;
#pragma GCC unroll 4
  for (int r = 0; r < kRows; ++r) {
    const int y = y0 + r;
    Lane& lane = lanes[r];
    // Errors from the rows above that are final now go into the row's input at once;
    // those of rows still running (in this pass, or on another thread) are read live.
    const bool live1 = r >= 1 || kThreaded, live2 = K.rows == 3 && (r >= 2 || kThreaded);
    const int32_t* in1 = y >= 1 ? im.slot(y - 1, 0) : im.zeros + kPad;
    const int32_t* in2 = y >= 2 ? im.slot(y - 2, 1) : im.zeros + kPad;
    lane.in1 = live1 ? in1 : im.zeros + kPad;
    lane.in2 = live2 ? in2 : im.zeros + kPad;
    lane.out1 = im.slot(y, 0);
    lane.out2 = im.slot(y, 1);
    std::fill(lane.out1 - kPad, lane.out1 + w + kPad, 0);
    if constexpr (K.rows == 3) std::fill(lane.out2 - kPad, lane.out2 + w + kPad, 0);
    lane.dst = im.dst.row(y);
    int32_t* value = pre + static_cast<size_t>(r) * w;
    const float* src = im.src.row(y);
    for (int x = 0; x < w; ++x) value[x] = static_cast<int32_t>(std::clamp(src[x], im.lo, im.hi) * kOne + 0.5f);
    if (!live1) {
      for (int x = 0; x < w; ++x) value[x] += in1[x];
    }
    if (K.rows == 3 && !live2) {
      for (int x = 0; x < w; ++x) value[x] += in2[x];
    }
    lane.pre = value;
  }

  auto pixel = [&](Lane& lane, int r, int p) __attribute__((always_inline)) {
    const int x = kDir > 0 ? p : w - 1 - p;
    int32_t u = lane.pre[x] + lane.carry1;
    if (r >= 1 || kThreaded) u += lane.in1[x];
    if (K.rows == 3 && (r >= 2 || kThreaded)) u += lane.in2[x];
    diffuse_pixel<K, kDir>(u, x, d, lane);
  };
  // Ticks where some row starts, ends or folds its left edge (which must happen before
  // the row below reads pixel 0) check every row; the ticks between run them all plainly.
  auto edge_tick = [&](int t) {
#pragma GCC unroll 4
    for (int r = 0; r < kRows; ++r) {
      const int p = t - r * kLag;
      if (p < 0 || p >= w) continue;
      Lane& lane = lanes[r];
      if (kDir > 0 && p == kLag) {
        fold_left(lane.out1);
        if constexpr (K.rows == 3) fold_left(lane.out2);
      }
      pixel(lane, r, p);
      if (p == w - 1) {
        // The same-row error that ran past the end goes down to the last pixel's neighbour below.
        lane.out1[kDir > 0 ? w - 1 : 0] += lane.carry1 + lane.carry2;
        if (kDir < 0 || w <= kLag) {
          fold_left(lane.out1);
          if constexpr (K.rows == 3) fold_left(lane.out2);
        }
        fold_right(lane.out1, w);
        if constexpr (K.rows == 3) fold_right(lane.out2, w);
      }
    }
  };
  const int last = y0 + kRows - 1;
  auto sync = [&](int t) {
    if constexpr (kThreaded) {
      if (t % im.chunk == 0) {
        im.wave->publish(last, std::clamp(t - (kRows - 1) * kLag, 0, w));
        if (y0 > 0) im.wave->wait(y0 - 1, std::min(w, t + im.chunk + kReach));
      }
    }
  };
  const int span = w + (kRows - 1) * kLag;
  const int plain_begin = std::min(span, kRows * kLag + 1);
  const int plain_end = std::max(plain_begin, w - 1);
  int t = 0;
  for (; t < plain_begin; ++t) {
    sync(t);
    edge_tick(t);
  }
  while (t < plain_end) {
    sync(t);
    const int stop = kThreaded ? std::min(plain_end, (t / im.chunk + 1) * im.chunk) : plain_end;
    for (; t < stop; ++t) {
#pragma GCC unroll 4
      for (int r = 0; r < kRows; ++r) pixel(lanes[r], r, t - r * kLag);
    }
  }
  for (; t < span; ++t) {
    sync(t);
    edge_tick(t);
  }
  if constexpr (kThreaded) im.wave->publish(last, w);
}

// Rows diffused together in one pass of a raster scan.
constexpr int kRowsPerPass = 2;

template <const Kernel& K, class Decide>
LevelFrame diffuse(const Frame<float>& linear, const FixedLevels& L, const Decide& d, Scan scan, int threads) {
  const int w = linear.width(), h = linear.height();
  LevelFrame out(w, h, 1);
  if (w == 0 || h == 0) return out;
  if (scan == Scan::kSerpentine) threads = 1;
  threads = std::clamp(threads, 1, std::min(h, 64));
  // Ring of per-row outgoing buffers. Row s writes only its own; a slot is reused by row
  // s + ring only after every row that reads it has finished: when a thread starts a
  // pass, its previous pass (threads passes back) and every pass before are done.
  const int ring = threads * kRowsPerPass + 3;
  const size_t stride = static_cast<size_t>(w) + 2 * kPad;
  std::vector<int32_t> buffers(static_cast<size_t>(ring) * 2 * stride, 0);
  const std::vector<int32_t> zeros(stride, 0);
  const float lo = static_cast<float>(L.lo) / kOne, hi = static_cast<float>(L.hi) / kOne;
  Wavefront wave(threads > 1 ? h : 0);
  const Image im{linear, out, w, h, lo, hi, buffers.data(), stride, ring, zeros.data(), &wave, wavefront_chunk(w)};
  std::vector<int32_t> pre(static_cast<size_t>(kRowsPerPass) * w);
  if (scan == Scan::kSerpentine) {
    for (int y = 0; y < h; ++y) {
      if (y & 1) diffuse_rows<K, Decide, 1, -1, false>(im, d, y, pre.data());
      else diffuse_rows<K, Decide, 1, 1, false>(im, d, y, pre.data());
    }
    return out;
  }
  // Passes of kRowsPerPass rows, then single rows for the remainder.
  const int full = h / kRowsPerPass, passes = full + h % kRowsPerPass;
  auto first_row = [&](int pass) { return pass < full ? pass * kRowsPerPass : full * kRowsPerPass + (pass - full); };
  if (threads == 1) {
    for (int pass = 0; pass < passes; ++pass) {
      if (pass < full) diffuse_rows<K, Decide, kRowsPerPass, 1, false>(im, d, first_row(pass), pre.data());
      else diffuse_rows<K, Decide, 1, 1, false>(im, d, first_row(pass), pre.data());
    }
    return out;
  }
  auto worker = [&](int first) {
    std::vector<int32_t> own(static_cast<size_t>(kRowsPerPass) * w);
    for (int pass = first; pass < passes; pass += threads) {
      if (pass < full) diffuse_rows<K, Decide, kRowsPerPass, 1, true>(im, d, first_row(pass), own.data());
      else diffuse_rows<K, Decide, 1, 1, true>(im, d, first_row(pass), own.data());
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
  if (levels.levels() == 2) return diffuse<K>(linear, L, TwoLevels(L), o.scan, o.threads);
  if (levels.levels() <= 4) return diffuse<K>(linear, L, FewLevels<4>(L), o.scan, o.threads);
  return diffuse<K>(linear, L, ManyLevels(L), o.scan, o.threads);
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
