#include "host/shade/raster.h"

#include <immintrin.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <mutex>
#include <thread>

#include "driver/error.h"

namespace phosphor::shade {

void VisibilityBuffer::reset(int w, int h, bool only_depth) {
  width = w;
  height = h;
  depth_only = only_depth;
  const size_t n = static_cast<size_t>(w) * h;
  depth.resize(n);
  if (only_depth) {
    triangle.clear();
    b1.clear();
    b2.clear();
  } else {
    triangle.resize(n);
    b1.resize(n);  // read only where a triangle was drawn, so never cleared
    b2.resize(n);
  }
  pending_clear = true;
}

glm::dmat4 view_projection(const Camera& camera, int width, int height) {
  const glm::dmat4 view = glm::lookAt(camera.eye, camera.target, camera.up);
  const glm::dmat4 proj = glm::perspective(glm::radians(camera.fov_y_degrees),
                                           static_cast<double>(width) / height, camera.near_plane,
                                           camera.far_plane);
  return proj * view;
}

float far_key(const Camera& camera) { return static_cast<float>(1.0 / camera.far_plane); }

namespace {

// Runs fn over [0, n) on `threads` fresh threads (the calling one included).
void spawn_for(int n, int threads, const std::function<void(int)>& fn) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

// Worker threads that stay alive between calls: a frame makes several parallel passes,
// and starting threads for each costs more than small passes take.
class WorkerPool {
 public:
  static WorkerPool& instance() {
    static WorkerPool pool;
    return pool;
  }
  ~WorkerPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
  }

  // False when the pool cannot take the job (busy with another caller, called from one of
  // its own workers, or in a forked child that has no workers): run it another way.
  bool run(int n, int threads, const std::function<void(int)>& fn) {
    if (in_worker_ || getpid() != pid_) return false;
    std::unique_lock<std::mutex> caller(busy_, std::try_to_lock);
    if (!caller.owns_lock()) return false;
    const int helpers = std::min(threads - 1, kMaxWorkers);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      while (static_cast<int>(workers_.size()) < helpers) {
        const int id = static_cast<int>(workers_.size());
        workers_.emplace_back([this, id] { work(id); });
      }
      fn_ = &fn;
      n_ = n;
      next_ = 0;
      helpers_ = helpers;
      finished_ = 0;
      error_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    std::exception_ptr error = drain();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == helpers_; });
    fn_ = nullptr;
    if (!error) error = error_;
    lock.unlock();
    if (error) std::rethrow_exception(error);
    return true;
  }

 private:
  static constexpr int kMaxWorkers = 255;
  WorkerPool() : pid_(getpid()) {}

  // Runs this thread's share of the current job; an exception is handed back, not thrown.
  std::exception_ptr drain() noexcept {
    try {
      for (int i = next_++; i < n_; i = next_++) (*fn_)(i);
    } catch (...) {
      return std::current_exception();
    }
    return nullptr;
  }

  void work(int id) {
    in_worker_ = true;
    uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (id >= helpers_) continue;  // this job wants fewer threads
      lock.unlock();
      const std::exception_ptr error = drain();
      lock.lock();
      if (error && !error_) error_ = error;
      if (++finished_ == helpers_) done_.notify_one();
    }
  }

  const pid_t pid_;
  std::mutex busy_;   // one caller at a time
  std::mutex mutex_;  // guards the job fields below
  std::condition_variable wake_, done_;
  std::vector<std::thread> workers_;
  const std::function<void(int)>* fn_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};
  int helpers_ = 0;
  int finished_ = 0;
  uint64_t generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
  static thread_local bool in_worker_;
};
thread_local bool WorkerPool::in_worker_ = false;

}  // namespace

void parallel_for(int n, int threads, const std::function<void(int)>& fn) {
  threads = std::max(1, std::min(threads, n));
  if (threads == 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  if (!WorkerPool::instance().run(n, threads, fn)) spawn_for(n, threads, fn);
}

namespace {

constexpr int kSubBits = 8;
constexpr int64_t kSub = 1 << kSubBits;
// Guard band in NDC units: |x/w|, |y/w| ≤ kGuard keeps fixed-point coordinates below
// 2^29 for frames up to 16384 px, so edge products stay inside int64.
constexpr double kGuard = 64.0;

// Per-vertex outcodes, computed once per vertex so a triangle's accept/reject tests are
// three loads and bit operations.
enum : uint8_t {
  kRightOut = 1,        // x > w
  kLeftOut = 2,         // x < −w
  kTopOut = 4,          // y > w
  kBottomOut = 8,       // y < −w
  kNearOut = 16,        // z + w < 0
  kOutsideFrustum = kRightOut | kLeftOut | kTopOut | kBottomOut | kNearOut,
  kOutsideGuard = 32,   // not (z + w ≥ 0, |x| ≤ kGuard·w, |y| ≤ kGuard·w): needs clipping
  kNonFinite = 64,
};

[[gnu::always_inline]] inline uint8_t outcode(const glm::dvec4& p) {
  uint8_t code = 0;
  if (p.x > p.w) code |= kRightOut;
  if (p.x < -p.w) code |= kLeftOut;
  if (p.y > p.w) code |= kTopOut;
  if (p.y < -p.w) code |= kBottomOut;
  if (p.z + p.w < 0) code |= kNearOut;
  const double gw = kGuard * p.w;
  if (!(p.z + p.w >= 0 && std::abs(p.x) <= gw && std::abs(p.y) <= gw)) code |= kOutsideGuard;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.w)) code |= kNonFinite;
  return code;
}

struct ClipVertex {
  glm::dvec4 clip;
  double b1, b2;  // barycentrics in the original triangle
};

// Sutherland–Hodgman against one plane: keep dist(v) ≥ 0.
template <typename Dist>
int clip_plane(const ClipVertex* in, int n, ClipVertex* out, Dist dist) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const double da = dist(a.clip), db = dist(b.clip);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      out[m++] = {a.clip + t * (b.clip - a.clip), a.b1 + t * (b.b1 - a.b1), a.b2 + t * (b.b2 - a.b2)};
    }
  }
  return m;
}

struct Setup {
  int64_t x[3], y[3];  // fixed point, 8 sub-pixel bits
  float key[3];
  float inv_w[3];
  float ob1[3], ob2[3];  // original-triangle barycentrics at each vertex
  uint32_t triangle;
  bool clipped;
  bool swapped;  // vertices 1 and 2 exchanged to make the area positive
  float inv_area;  // 1 / twice the screen area, in fixed-point units
  int bx0, by0, bx1, by1;  // pixel bounding box, inclusive, clamped to the frame
};

struct Screen {
  int64_t x, y;  // fixed point
  float key, inv_w, b1, b2;
};

struct Context {
  const RasterJob& job;
  int width, height;
  std::vector<glm::dvec4>& clip;  // per geometry vertex
  std::vector<Screen>& screen;    // per geometry vertex (valid where w > 0)
  std::vector<uint8_t>& code;     // per geometry vertex: outcode()
};

inline Screen to_screen(const Context& c, const glm::dvec4& clip, double b1, double b2) {
  const double inv_w = 1.0 / clip.w;
  const double nx = clip.x * inv_w, ny = clip.y * inv_w, nz = clip.z * inv_w;
  const double sx = (nx * 0.5 + 0.5) * c.width, sy = (0.5 - ny * 0.5) * c.height;
  float key;
  float iw;
  if (c.job.projection == Projection::kPerspective) {
    key = static_cast<float>(inv_w);
    iw = key;
  } else {
    key = static_cast<float>(0.5 - 0.5 * nz);
    iw = 1.0f;
  }
  // Round to the sub-pixel grid (inline; llround is a libm call).
  const double fx = sx * kSub, fy = sy * kSub;
  return {static_cast<int64_t>(fx + (fx >= 0 ? 0.5 : -0.5)), static_cast<int64_t>(fy + (fy >= 0 ? 0.5 : -0.5)), key, iw,
          static_cast<float>(b1), static_cast<float>(b2)};
}

bool top_left(int64_t ax, int64_t ay, int64_t bx, int64_t by) {
  const int64_t dy = by - ay, dx = bx - ax;
  return (dy == 0 && dx > 0) || dy < 0;
}

// Appends the setup of the screen triangle (v0, va, vb) unless it is degenerate, culled
// (cull: a back face) or covers no pixel centre. `clipped`: a piece of a clipped triangle,
// whose vertices carry their barycentrics in the original; otherwise the vertices are the
// original's own, in order.
inline void emit_triangle(const Context& c, const Screen& v0, const Screen& va, const Screen& vb, uint32_t tri,
                          bool clipped, bool cull, std::vector<Setup>& out) {
  const int64_t area = (va.x - v0.x) * (vb.y - v0.y) - (va.y - v0.y) * (vb.x - v0.x);
  if (area == 0) return;
  // Front faces (counter-clockwise in NDC) have area < 0 once y points down.
  if (cull && area > 0) return;
  const bool swapped = area < 0;
  const Screen& v1 = swapped ? vb : va;
  const Screen& v2 = swapped ? va : vb;
  const int64_t minx = std::min({v0.x, v1.x, v2.x}), maxx = std::max({v0.x, v1.x, v2.x});
  const int64_t miny = std::min({v0.y, v1.y, v2.y}), maxy = std::max({v0.y, v1.y, v2.y});
  // Pixel centres sit at (i + 0.5)·kSub.
  const int bx0 = static_cast<int>(std::max<int64_t>(0, (minx - kSub / 2 + kSub - 1) >> kSubBits));
  const int by0 = static_cast<int>(std::max<int64_t>(0, (miny - kSub / 2 + kSub - 1) >> kSubBits));
  const int bx1 = static_cast<int>(std::min<int64_t>(c.width - 1, (maxx - kSub / 2) >> kSubBits));
  const int by1 = static_cast<int>(std::min<int64_t>(c.height - 1, (maxy - kSub / 2) >> kSubBits));
  if (bx0 > bx1 || by0 > by1) return;
  Setup& s = out.emplace_back();
  const Screen* v[3] = {&v0, &v1, &v2};
  for (int i = 0; i < 3; ++i) {
    s.x[i] = v[i]->x;
    s.y[i] = v[i]->y;
    s.key[i] = v[i]->key;
    s.inv_w[i] = v[i]->inv_w;
  }
  if (clipped) {
    for (int i = 0; i < 3; ++i) {
      s.ob1[i] = v[i]->b1;
      s.ob2[i] = v[i]->b2;
    }
  } else {  // the corners (0, 0), (1, 0), (0, 1), vertices 1 and 2 exchanged if swapped
    s.ob1[0] = 0.0f, s.ob1[1] = swapped ? 0.0f : 1.0f, s.ob1[2] = swapped ? 1.0f : 0.0f;
    s.ob2[0] = 0.0f, s.ob2[1] = swapped ? 1.0f : 0.0f, s.ob2[2] = swapped ? 0.0f : 1.0f;
  }
  s.triangle = tri;
  s.clipped = clipped;
  s.swapped = swapped;
  s.inv_area = static_cast<float>(1.0 / static_cast<double>(swapped ? -area : area));
  s.bx0 = bx0, s.by0 = by0, s.bx1 = bx1, s.by1 = by1;
}

void setup_triangle(const Context& c, uint32_t tri, std::vector<Setup>& out) {
  const Geometry& g = *c.job.geometry;
  const uint32_t* idx = &g.indices[3 * static_cast<size_t>(tri)];
  const uint8_t c0 = c.code[idx[0]], c1 = c.code[idx[1]], c2 = c.code[idx[2]];
  // Trivial reject: all three outside the same frustum side.
  if ((c0 & c1 & c2) & kOutsideFrustum) return;
  if ((c0 | c1 | c2) & kNonFinite) return;
  const bool cull = c.job.cull_back_faces && g.objects[g.triangle_object[tri]].closed;
  if (!((c0 | c1 | c2) & kOutsideGuard)) {
    emit_triangle(c, c.screen[idx[0]], c.screen[idx[1]], c.screen[idx[2]], tri, false, cull, out);
    return;
  }
  ClipVertex a[12], b[12];
  a[0] = {c.clip[idx[0]], 0.0, 0.0};
  a[1] = {c.clip[idx[1]], 1.0, 0.0};
  a[2] = {c.clip[idx[2]], 0.0, 1.0};
  int n = 3;
  n = clip_plane(a, n, b, [](const glm::dvec4& p) { return p.z + p.w; });
  // Keep w > 0 strictly even when near ≈ 0 (orthographic views have w = 1).
  n = clip_plane(b, n, a, [](const glm::dvec4& p) { return p.w - 1e-300; });
  n = clip_plane(a, n, b, [](const glm::dvec4& p) { return kGuard * p.w - p.x; });
  n = clip_plane(b, n, a, [](const glm::dvec4& p) { return kGuard * p.w + p.x; });
  n = clip_plane(a, n, b, [](const glm::dvec4& p) { return kGuard * p.w - p.y; });
  n = clip_plane(b, n, a, [](const glm::dvec4& p) { return kGuard * p.w + p.y; });
  Screen sv[12];
  for (int k = 0; k < n; ++k) sv[k] = to_screen(c, a[k].clip, a[k].b1, a[k].b2);
  // The clipped polygon as a fan of triangles.
  for (int k = 1; k + 1 < n; ++k) emit_triangle(c, sv[0], sv[k], sv[k + 1], tri, true, cull, out);
}

// Rasterizes setup s inside the pixel rectangle [x0,x1]×[y0,y1]; frag(x, y, key, λ1, λ2).
template <typename Frag>
inline void raster_setup(const Setup& s, int x0, int y0, int x1, int y1, Frag&& frag) {
  x0 = std::max(x0, s.bx0);
  y0 = std::max(y0, s.by0);
  x1 = std::min(x1, s.bx1);
  y1 = std::min(y1, s.by1);
  if (x0 > x1 || y0 > y1) return;
  // Edge i is opposite vertex i: e0 = E(v1→v2), e1 = E(v2→v0), e2 = E(v0→v1).
  const int i0[3] = {1, 2, 0}, i1[3] = {2, 0, 1};
  int64_t e_row[3], step_x[3], step_y[3], bias[3];
  const int64_t px = static_cast<int64_t>(x0) * kSub + kSub / 2;
  const int64_t py = static_cast<int64_t>(y0) * kSub + kSub / 2;
  for (int e = 0; e < 3; ++e) {
    const int64_t ax = s.x[i0[e]], ay = s.y[i0[e]], bx = s.x[i1[e]], by = s.y[i1[e]];
    e_row[e] = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    step_x[e] = -(by - ay) * kSub;
    step_y[e] = (bx - ax) * kSub;
    bias[e] = top_left(ax, ay, bx, by) ? 0 : -1;
    e_row[e] += bias[e];
  }
  const float inv_area = s.inv_area;
  for (int y = y0; y <= y1; ++y) {
    int64_t e0 = e_row[0], e1 = e_row[1], e2 = e_row[2];
    for (int x = x0; x <= x1; ++x) {
      if ((e0 | e1 | e2) >= 0) {
        const float l1 = static_cast<float>(e1 - bias[1]) * inv_area;
        const float l2 = static_cast<float>(e2 - bias[2]) * inv_area;
        frag(x, y, l1, l2);
      }
      e0 += step_x[0];
      e1 += step_x[1];
      e2 += step_x[2];
    }
    e_row[0] += step_y[0];
    e_row[1] += step_y[1];
    e_row[2] += step_y[2];
  }
}

// Barycentrics of the original triangle from the setup's screen barycentrics.
inline void original_barycentrics(const Setup& s, float l1, float l2, float key, float& b1, float& b2) {
  const float l0 = 1.0f - l1 - l2;
  const float q0 = l0 * s.inv_w[0], q1 = l1 * s.inv_w[1], q2 = l2 * s.inv_w[2];
  const float inv_sum = 1.0f / (q0 + q1 + q2);
  (void)key;
  const float c1 = q1 * inv_sum, c2 = q2 * inv_sum;
  if (!s.clipped) {
    b1 = s.swapped ? c2 : c1;
    b2 = s.swapped ? c1 : c2;
  } else {
    const float c0 = 1.0f - c1 - c2;
    b1 = c0 * s.ob1[0] + c1 * s.ob1[1] + c2 * s.ob1[2];
    b2 = c0 * s.ob2[0] + c1 * s.ob2[1] + c2 * s.ob2[2];
  }
}

inline float interpolate_key(const Setup& s, float l1, float l2) {
  return s.key[0] + l1 * (s.key[1] - s.key[0]) + l2 * (s.key[2] - s.key[0]);
}

// The visibility-buffer loop of raster_setup() four pixels at a time (AVX2). It takes a
// setup only where its edge values stay within ±2^51 over the rectangle (true for any
// triangle that is not far out in the guard band): there a 64-bit edge value converts to
// double exactly, so the float made from it is the one the scalar loop makes, and every
// later step is the same IEEE operation in the same order, so the buffer is bit-identical.
// Returns false, having drawn nothing, for a setup outside that range.
constexpr int kMinSimdWidth = 6;

// int64 → double, exact for |v| < 2^51: add the bits of 2^52 + 2^51, subtract it as a double.
__attribute__((target("avx2"))) inline __m256d exact_double(__m256i v) {
  const __m256d magic = _mm256_set1_pd(6755399441055744.0);
  return _mm256_sub_pd(_mm256_castsi256_pd(_mm256_add_epi64(v, _mm256_castpd_si256(magic))), magic);
}

__attribute__((target("avx2"))) bool raster_visibility_avx2(const Setup& s, int x0, int y0, int x1, int y1,
                                                            float min_key, VisibilityBuffer& out) {
  x0 = std::max(x0, s.bx0);
  y0 = std::max(y0, s.by0);
  x1 = std::min(x1, s.bx1);
  y1 = std::min(y1, s.by1);
  if (x0 > x1 || y0 > y1) return true;
  // Small setups (a few pixels) cost more to set up for SIMD than they save: scalar.
  if (x1 - x0 < kMinSimdWidth - 1) return false;
  constexpr int64_t kExactLimit = int64_t{1} << 51;
  const int i0[3] = {1, 2, 0}, i1[3] = {2, 0, 1};
  int64_t e_row[3], step_x[3], step_y[3], bias[3];
  const int64_t px = static_cast<int64_t>(x0) * kSub + kSub / 2;
  const int64_t py = static_cast<int64_t>(y0) * kSub + kSub / 2;
  const int64_t span_x = static_cast<int64_t>(x1 - x0 + 4) * kSub;  // lanes run up to 3 px past x1
  const int64_t span_y = static_cast<int64_t>(y1 - y0 + 1) * kSub;
  for (int e = 0; e < 3; ++e) {
    const int64_t ax = s.x[i0[e]], ay = s.y[i0[e]], bx = s.x[i1[e]], by = s.y[i1[e]];
    e_row[e] = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    // An edge function is affine: its extremes over the rectangle are at the corners.
    if (std::abs(e_row[e]) + std::abs(by - ay) * span_x + std::abs(bx - ax) * span_y + 1 >= kExactLimit) return false;
    step_x[e] = -(by - ay) * kSub;
    step_y[e] = (bx - ax) * kSub;
    bias[e] = top_left(ax, ay, bx, by) ? 0 : -1;
    e_row[e] += bias[e];
  }
  __m256i lane_step[3], group_step[3];
  for (int e = 0; e < 3; ++e) {
    lane_step[e] = _mm256_set_epi64x(3 * step_x[e], 2 * step_x[e], step_x[e], 0);
    group_step[e] = _mm256_set1_epi64x(4 * step_x[e]);
  }
  const __m256i unbias1 = _mm256_set1_epi64x(-bias[1]), unbias2 = _mm256_set1_epi64x(-bias[2]);
  const __m128 inv_area = _mm_set1_ps(s.inv_area);
  const __m128 key0 = _mm_set1_ps(s.key[0]), dkey1 = _mm_set1_ps(s.key[1] - s.key[0]),
               dkey2 = _mm_set1_ps(s.key[2] - s.key[0]);
  const __m128 floor_key = _mm_set1_ps(min_key), one = _mm_set1_ps(1.0f);
  const __m128 iw0 = _mm_set1_ps(s.inv_w[0]), iw1 = _mm_set1_ps(s.inv_w[1]), iw2 = _mm_set1_ps(s.inv_w[2]);
  const __m128 o10 = _mm_set1_ps(s.ob1[0]), o11 = _mm_set1_ps(s.ob1[1]), o12 = _mm_set1_ps(s.ob1[2]);
  const __m128 o20 = _mm_set1_ps(s.ob2[0]), o21 = _mm_set1_ps(s.ob2[1]), o22 = _mm_set1_ps(s.ob2[2]);
  const __m128i triangle = _mm_set1_epi32(static_cast<int>(s.triangle));
  const __m128i lane_bit = _mm_set_epi32(8, 4, 2, 1);
  for (int y = y0; y <= y1; ++y) {
    __m256i ev0 = _mm256_add_epi64(_mm256_set1_epi64x(e_row[0]), lane_step[0]);
    __m256i ev1 = _mm256_add_epi64(_mm256_set1_epi64x(e_row[1]), lane_step[1]);
    __m256i ev2 = _mm256_add_epi64(_mm256_set1_epi64x(e_row[2]), lane_step[2]);
    const size_t row = out.index(0, y);
    for (int x = x0; x <= x1; x += 4) {
      // Sign bits: a lane is inside when no edge value is negative.
      const int outside = _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_or_si256(_mm256_or_si256(ev0, ev1), ev2)));
      const int in_row = x1 - x >= 3 ? 0xf : (1 << (x1 - x + 1)) - 1;
      const int inside = ~outside & in_row;
      if (inside) {
        const __m128 l1 = _mm_mul_ps(_mm256_cvtpd_ps(exact_double(_mm256_add_epi64(ev1, unbias1))), inv_area);
        const __m128 l2 = _mm_mul_ps(_mm256_cvtpd_ps(exact_double(_mm256_add_epi64(ev2, unbias2))), inv_area);
        const __m128 key = _mm_add_ps(_mm_add_ps(key0, _mm_mul_ps(l1, dkey1)), _mm_mul_ps(l2, dkey2));
        const __m128i inside_mask = _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(inside), lane_bit), lane_bit);
        float* depth = out.depth.data() + row + x;
        const __m128 old = _mm_maskload_ps(depth, inside_mask);
        const __m128 nearer = _mm_and_ps(_mm_cmp_ps(key, old, _CMP_GT_OQ), _mm_cmp_ps(key, floor_key, _CMP_GE_OQ));
        const __m128i write = _mm_and_si128(_mm_castps_si128(nearer), inside_mask);
        if (_mm_movemask_ps(_mm_castsi128_ps(write))) {
          _mm_maskstore_ps(depth, write, key);
          _mm_maskstore_epi32(reinterpret_cast<int*>(out.triangle.data() + row + x), write, triangle);
          const __m128 l0 = _mm_sub_ps(_mm_sub_ps(one, l1), l2);
          const __m128 q0 = _mm_mul_ps(l0, iw0), q1 = _mm_mul_ps(l1, iw1), q2 = _mm_mul_ps(l2, iw2);
          const __m128 inv_sum = _mm_div_ps(one, _mm_add_ps(_mm_add_ps(q0, q1), q2));
          const __m128 c1 = _mm_mul_ps(q1, inv_sum), c2 = _mm_mul_ps(q2, inv_sum);
          __m128 b1, b2;
          if (!s.clipped) {
            b1 = s.swapped ? c2 : c1;
            b2 = s.swapped ? c1 : c2;
          } else {
            const __m128 c0 = _mm_sub_ps(_mm_sub_ps(one, c1), c2);
            b1 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, o10), _mm_mul_ps(c1, o11)), _mm_mul_ps(c2, o12));
            b2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c0, o20), _mm_mul_ps(c1, o21)), _mm_mul_ps(c2, o22));
          }
          _mm_maskstore_ps(out.b1.data() + row + x, write, b1);
          _mm_maskstore_ps(out.b2.data() + row + x, write, b2);
        }
      }
      ev0 = _mm256_add_epi64(ev0, group_step[0]);
      ev1 = _mm256_add_epi64(ev1, group_step[1]);
      ev2 = _mm256_add_epi64(ev2, group_step[2]);
    }
    e_row[0] += step_y[0];
    e_row[1] += step_y[1];
    e_row[2] += step_y[2];
  }
  return true;
}

bool cpu_has_avx2() {
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
}

// Vertices [lo, hi) of c's geometry into clip space, their outcodes and (in front of the eye)
// screen positions. Built twice, for the baseline and for AVX2: with no contraction and no
// reassociation both perform the same IEEE operations, so they give the same bits.
[[gnu::always_inline]] inline void transform_vertices(Context& c, size_t lo, size_t hi) {
  const Geometry& g = *c.job.geometry;
  for (size_t i = lo; i < hi; ++i) {
    c.clip[i] = c.job.view_projection * glm::dvec4(g.positions[i], 1.0);
    c.code[i] = outcode(c.clip[i]);
    if (c.clip[i].w > 0) c.screen[i] = to_screen(c, c.clip[i], 0.0, 0.0);
  }
}
__attribute__((target("avx2"))) void transform_vertices_avx2(Context& c, size_t lo, size_t hi) {
  transform_vertices(c, lo, hi);
}
void transform_vertices_baseline(Context& c, size_t lo, size_t hi) { transform_vertices(c, lo, hi); }

// Transforms every vertex (unless `transformed`: c's vertex arrays hold them already), sets
// up the job's triangles into `setups`, `threads` slices in order, and bins each slice's
// setups into tiles: bins[slice][tile] lists the slice's setups touching the tile, in order.
void setup_all(Context& c, bool transformed, std::vector<std::vector<Setup>>& setups,
               std::vector<std::vector<std::vector<uint32_t>>>& bins) {
  const Geometry& g = *c.job.geometry;
  const int threads = std::max(1, c.job.threads);
  c.clip.resize(g.positions.size());
  c.screen.resize(g.positions.size());
  c.code.resize(g.positions.size());
  const int vchunks = static_cast<int>(std::min<size_t>(threads, std::max<size_t>(1, g.positions.size() / 4096 + 1)));
  const bool simd = c.job.simd && cpu_has_avx2();
  if (!transformed) parallel_for(vchunks, threads, [&](int k) {
    const size_t n = g.positions.size();
    const size_t lo = n * k / vchunks, hi = n * (k + 1) / vchunks;
    if (simd) transform_vertices_avx2(c, lo, hi);
    else transform_vertices_baseline(c, lo, hi);
  });
  const std::vector<uint32_t>& tris = *c.job.triangles;
  const int slices = static_cast<int>(std::min<size_t>(threads, std::max<size_t>(1, tris.size() / 2048 + 1)));
  setups.resize(slices);
  bins.resize(slices);
  const int tiles_x = (c.width + kTileSize - 1) / kTileSize;
  const int tiles = tile_count(c.width, c.height);
  parallel_for(slices, threads, [&](int k) {
    const size_t lo = tris.size() * k / slices, hi = tris.size() * (k + 1) / slices;
    std::vector<Setup>& out = setups[k];
    out.clear();
    out.reserve(hi - lo);
    bins[k].resize(tiles);
    for (auto& bin : bins[k]) bin.clear();
    for (size_t i = lo; i < hi; ++i) setup_triangle(c, tris[i], out);
    // Binned by the thread that made the slice, with no wait for the other slices.
    std::vector<std::vector<uint32_t>>& bin = bins[k];
    for (uint32_t n = 0; n < out.size(); ++n) {
      const Setup& s = out[n];
      for (int ty = s.by0 / kTileSize; ty <= s.by1 / kTileSize; ++ty) {
        for (int tx = s.bx0 / kTileSize; tx <= s.bx1 / kTileSize; ++tx) bin[ty * tiles_x + tx].push_back(n);
      }
    }
  });
}

// What a scratch's vertex arrays were last transformed for.
struct VertexTransform {
  const Geometry* geometry = nullptr;
  size_t vertices = 0;
  glm::dmat4 view_projection{0.0};
  Projection projection = Projection::kPerspective;
  int width = 0, height = 0;
  bool operator==(const VertexTransform&) const = default;
};

}  // namespace

struct RasterScratch::Buffers {
  VertexTransform transformed;  // what clip, screen and code hold (geometry null: nothing)
  std::vector<glm::dvec4> clip;
  std::vector<Screen> screen;
  std::vector<uint8_t> code;
  std::vector<std::vector<Setup>> setups;                // per slice of the triangle list
  std::vector<std::vector<std::vector<uint32_t>>> bins;  // per slice, per tile: setup indices
};
RasterScratch::RasterScratch() : buffers_(std::make_unique<Buffers>()) {}
RasterScratch::~RasterScratch() = default;

namespace {

// Sets up the job's triangles, bins them into tiles, and for each tile calls
// tile_fn(t, x0, y0, x1, y1, each_setup) on one of the job's threads, where
// each_setup(f) calls f(setup) for every setup touching the tile, in list order.
template <typename TileFn>
void for_each_tile_setup(const RasterJob& job, int width, int height, TileFn&& tile_fn) {
  RasterScratch local;
  RasterScratch::Buffers& b = (job.scratch ? *job.scratch : local).buffers();
  Context c{job, width, height, b.clip, b.screen, b.code};
  const VertexTransform transform{job.geometry, job.geometry->positions.size(), job.view_projection, job.projection,
                                  width, height};
  const bool transformed = job.reuse_vertices && b.transformed == transform;
  b.transformed = {};  // invalid while the arrays change (and if setting up throws)
  const std::vector<std::vector<Setup>>& setups = b.setups;
  const std::vector<std::vector<std::vector<uint32_t>>>& bins = b.bins;
  setup_all(c, transformed, b.setups, b.bins);
  b.transformed = transform;
  const int tiles_x = (width + kTileSize - 1) / kTileSize;
  const int tiles = tile_count(width, height);
  parallel_for(tiles, job.threads, [&](int t) {
    const int x0 = (t % tiles_x) * kTileSize, y0 = (t / tiles_x) * kTileSize;
    const int x1 = std::min(width, x0 + kTileSize) - 1, y1 = std::min(height, y0 + kTileSize) - 1;
    tile_fn(t, x0, y0, x1, y1, [&](auto&& per_setup) {
      for (size_t k = 0; k < setups.size(); ++k) {
        for (uint32_t i : bins[k][t]) per_setup(setups[k][i]);
      }
    });
  });
}

}  // namespace

int tile_count(int width, int height) {
  return ((width + kTileSize - 1) / kTileSize) * ((height + kTileSize - 1) / kTileSize);
}

void rasterize(const RasterJob& job, VisibilityBuffer& out) {
  const float min_key = job.min_key;
  const bool clear = out.pending_clear;
  const bool simd = job.simd && cpu_has_avx2();
  auto clear_tile = [&](int x0, int y0, int x1, int y1) {
    if (!clear) return;
    for (int y = y0; y <= y1; ++y) {
      const size_t a = out.index(x0, y), b = out.index(x1, y) + 1;
      std::fill(out.depth.begin() + a, out.depth.begin() + b, 0.0f);
      if (!out.depth_only) std::fill(out.triangle.begin() + a, out.triangle.begin() + b, kNoTriangle);
    }
  };
  for_each_tile_setup(job, out.width, out.height, [&](int, int x0, int y0, int x1, int y1, auto&& each_setup) {
    clear_tile(x0, y0, x1, y1);
    each_setup([&](const Setup& s) {
      if (out.depth_only) {
        raster_setup(s, x0, y0, x1, y1, [&](int x, int y, float l1, float l2) {
          const float key = interpolate_key(s, l1, l2);
          const size_t p = out.index(x, y);
          if (key > out.depth[p] && key >= min_key) out.depth[p] = key;
        });
      } else {
        if (simd && raster_visibility_avx2(s, x0, y0, x1, y1, min_key, out)) return;
        raster_setup(s, x0, y0, x1, y1, [&](int x, int y, float l1, float l2) {
          const float key = interpolate_key(s, l1, l2);
          const size_t p = out.index(x, y);
          if (key > out.depth[p] && key >= min_key) {
            out.depth[p] = key;
            out.triangle[p] = s.triangle;
            original_barycentrics(s, l1, l2, key, out.b1[p], out.b2[p]);
          }
        });
      }
    });
  });
  out.pending_clear = false;
}

void for_each_fragment(const RasterJob& job, int width, int height, const VisibilityBuffer* nearer_than,
                       const FragmentVisitor& visit) {
  if (nearer_than && (nearer_than->width != width || nearer_than->height != height || nearer_than->pending_clear)) {
    throw Error(ErrorCode::kInternal, "for_each_fragment: the depth-test buffer must be drawn at the frame's size first");
  }
  const float* const depth = nearer_than ? nearer_than->depth.data() : nullptr;
  for_each_tile_setup(job, width, height, [&](int t, int x0, int y0, int x1, int y1, auto&& each_setup) {
    // A tile's fragments, in a buffer this thread reuses from tile to tile.
    thread_local std::vector<Fragment> spare;
    std::vector<Fragment> fragments = std::move(spare);
    fragments.clear();
    each_setup([&](const Setup& s) {
      raster_setup(s, x0, y0, x1, y1, [&](int x, int y, float l1, float l2) {
        const float key = interpolate_key(s, l1, l2);
        if (key < job.min_key) return;
        if (depth && !(key > depth[static_cast<size_t>(y) * width + x])) return;
        Fragment& f = fragments.emplace_back(Fragment{x, y, key, s.triangle, 0, 0});
        original_barycentrics(s, l1, l2, key, f.b1, f.b2);
      });
    });
    if (!fragments.empty()) visit(t, fragments.data(), fragments.size());
    spare = std::move(fragments);
  });
}

}  // namespace phosphor::shade
