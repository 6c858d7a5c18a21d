// Double-precision lanes for the shading kernel: a GCC vector of kLanes doubles and the
// few functions the model needs on it (sqrt, exp of a non-positive argument, log(1 − x),
// acos, atan2), written with plain arithmetic so every instruction set computes the same bits:
// the shading TU is built without FMA contraction, and the kernel's entry points are
// cloned per instruction set (kernel.cpp), so a lane op is one AVX2 instruction or two
// SSE2 ones with identical results (4 lanes: GCC lowers wider generic vectors' masks and
// selects to scalar code on AVX2). Double lanes, not float: cosⁿφ must keep
// a relative error ≤ 1e-6 up to n = 1e6, which float log/exp cannot give.
#pragma once

#include <cstdint>
#include <numbers>

// Lane functions pass 32-byte vectors by value; they are always inlined, so the note GCC
// gives about their calling convention without AVX-512 does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace phosphor::shade::simd {

inline constexpr int kLanes = 4;  // one AVX2 register
// Explicitly aligned: the baseline target would give these types 16-byte alignment, and
// the AVX2 clone's aligned loads need the full width.
inline constexpr int kLaneBytes = kLanes * 8;
typedef double V __attribute__((vector_size(kLaneBytes), aligned(kLaneBytes)));
typedef int64_t M __attribute__((vector_size(kLaneBytes), aligned(kLaneBytes)));  // lane masks: −1 or 0
typedef uint64_t U __attribute__((vector_size(kLaneBytes), aligned(kLaneBytes)));  // bit patterns

#define PHOSPHOR_LANES_INLINE [[gnu::always_inline]] inline

PHOSPHOR_LANES_INLINE V splat(double x) { return V{} + x; }
PHOSPHOR_LANES_INLINE V select(M m, V a, V b) { return m ? a : b; }
PHOSPHOR_LANES_INLINE V vmin(V a, V b) { return a < b ? a : b; }
PHOSPHOR_LANES_INLINE V vmax(V a, V b) { return a > b ? a : b; }
PHOSPHOR_LANES_INLINE V vabs(V a) { return (V)((M)a & (M{} + INT64_MAX)); }  // clears the sign bit
// {0, 1, …, kLanes − 1}: lane masks by index without lane-by-lane stores.
PHOSPHOR_LANES_INLINE V lane_index() {
  V r;
  for (int i = 0; i < kLanes; ++i) r[i] = i;
  return r;
}
PHOSPHOR_LANES_INLINE bool any(M m) {
  // Halves first: one vector OR, then two scalars (not four lane extractions).
  typedef int64_t Half __attribute__((vector_size(kLaneBytes / 2)));
  Half lo, hi;
  __builtin_memcpy(&lo, &m, sizeof lo);
  __builtin_memcpy(&hi, reinterpret_cast<const char*>(&m) + sizeof lo, sizeof hi);
  const Half r = lo | hi;
  int64_t out = 0;
  for (int i = 0; i < kLanes / 2; ++i) out |= r[i];
  return out != 0;
}
// Correctly rounded per lane (the TU is built with -fno-math-errno, so this is one
// square-root instruction per register).
PHOSPHOR_LANES_INLINE V vsqrt(V a) {
  V r;
  for (int i = 0; i < kLanes; ++i) r[i] = __builtin_sqrt(a[i]);
  return r;
}

// Rounded down per lane, exactly as floor(): |a| rounded to an integer by adding and
// removing 2⁵² (exact below 2⁵²; larger magnitudes are integers already), a's sign put back
// (so floor(−0) = −0), and one less where that rounded up. Whole-register arithmetic: a
// per-lane floor extracts and reinserts every lane (the baseline set has no such instruction).
PHOSPHOR_LANES_INLINE V vfloor(V a) {
  constexpr double kTwo52 = 4503599627370496.0;
  const M sign = M{} + INT64_MIN;  // the sign bit (splat(−0.0) would give +0: 0 + −0 = +0)
  const V magnitude = vabs(a);
  const V rounded = (V)((M)((magnitude + kTwo52) - kTwo52) | ((M)a & sign));
  const V down = (V)((M)(rounded > a) & (M)splat(1.0));
  return select(magnitude < kTwo52, rounded - down, a);  // NaN fails the test and is passed through
}

// 3-vectors of lanes (x, y, z), in the order glm evaluates them, so lane results equal
// glm::dot and glm::cross bit for bit.
PHOSPHOR_LANES_INLINE V dot(const V a[3], const V b[3]) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }
PHOSPHOR_LANES_INLINE void cross(const V x[3], const V y[3], V out[3]) {
  out[0] = x[1] * y[2] - y[1] * x[2];
  out[1] = x[2] * y[0] - y[2] * x[0];
  out[2] = x[0] * y[1] - y[0] * x[1];
}

// v / |v| per lane where |v|² is in (1e-300, 1e300), else the fallback.
PHOSPHOR_LANES_INLINE void unit_or(V v[3], const V fallback[3]) {
  const V l2 = dot(v, v);
  const M ok = (l2 > 1e-300) & (l2 < 1e300);
  const V inv = 1.0 / vsqrt(l2);
  for (int c = 0; c < 3; ++c) v[c] = select(ok, v[c] * inv, fallback[c]);
}

namespace detail {
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 with 32 low zero bits: k·kLn2Hi is exact
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;
inline constexpr double kShifter = 6755399441055744.0;        // 1.5·2⁵²: x + kShifter − kShifter = rint(x)
inline constexpr double kTwo52 = 4503599627370496.0;           // 2⁵²: small integers live in its low mantissa bits
inline constexpr double kExponentBias = kTwo52 + 1023.0;

// 1/j! for j = 2..12: eʳ = 1 + r + r²·Q(r), Q of degree 10 (Taylor; |r| ≤ ln2/2 leaves
// r¹³/13! ≤ 1.7e-16 relative).
inline constexpr double kExpQ[11] = {
    1.0 / 2, 1.0 / 6, 1.0 / 24, 1.0 / 120, 1.0 / 720, 1.0 / 5040, 1.0 / 40320, 1.0 / 362880,
    1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600};
// log m = 2s + s·R(s²) for s = (m − 1)/(m + 1), |s| ≤ 0.1716: fdlibm's (e_log.c) minimax
// R(z) = Lg₁z + … + Lg₇z⁷, error ≤ 2^−58.45 (the Taylor series of 2·atanh needs 10 terms).
inline constexpr double kLogR[7] = {6.666666666666735130e-01, 3.999999999940941908e-01, 2.857142874366239149e-01,
                                    2.222219843214978396e-01, 1.818357216161805012e-01, 1.531383769920937332e-01,
                                    1.479819860511658591e-01};
inline constexpr double kAsinP[6] = {1.66666666666666657415e-01, -3.25565818622400915405e-01, 2.01212532134862925881e-01,
                                     -4.00555345006794114027e-02, 7.91534994289814532176e-04, 3.47933107596021167570e-05};
inline constexpr double kAsinQ[4] = {-2.40339491173441421878e+00, 2.02094576023350569471e+00, -6.88283971605453293030e-01,
                                     7.70381505559019352791e-02};
// fdlibm's s_atan.c: atan t = t − t·(odd + even) for |t| ≤ 7/16, and π/4, π/2, π split
// into a double and the rest.
inline constexpr double kAtan[11] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                                     -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                                     6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                                     -3.65315727442169155270e-02, 1.62858201153657823623e-02};
inline constexpr double kQuarterPiHi = 7.85398163397448278999e-01, kQuarterPiLo = 3.06161699786838301793e-17;
inline constexpr double kHalfPiHi = 1.57079632679489655800e+00, kHalfPiLo = 6.12323399573676603587e-17;
inline constexpr double kPiHi = 3.14159265358979311600e+00, kPiLo = 1.22464679914735317720e-16;
}  // namespace detail

// e^e for e in [−745, 0] (callers clamp), relative error a few ulp; subnormal results
// are formed by scaling in two steps.
PHOSPHOR_LANES_INLINE V exp_nonpositive(V e) {
  using namespace detail;
  const V t = e * (1.0 / std::numbers::ln2) + kShifter;
  const V k = t - kShifter;
  const V r = (e - k * kLn2Hi) - k * kLn2Lo;  // |r| ≤ ln2/2
  // Estrin's scheme: the products of r², r⁴, r⁸ run beside the pairs instead of a chain of
  // 12 dependent multiply-adds (its latency, not its count, bounded the light loop).
  const V r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const V q01 = (kExpQ[0] + kExpQ[1] * r) + r2 * (kExpQ[2] + kExpQ[3] * r);
  const V q23 = (kExpQ[4] + kExpQ[5] * r) + r2 * (kExpQ[6] + kExpQ[7] * r);
  const V q45 = (kExpQ[8] + kExpQ[9] * r) + r2 * kExpQ[10];
  const V q = (q01 + r4 * q23) + r8 * q45;
  const V p = 1.0 + (r + r2 * q);
  // 2ᵏ in two normal factors (k ≥ −1075): k₁ = rint(k/2), k₂ = k − k₁, each ≥ −538. The
  // biased exponents are formed in the low mantissa bits of 2⁵² + 1023 + kᵢ.
  const V k1 = (k * 0.5 + kShifter) - kShifter, k2 = k - k1;
  const V s1 = (V)(((M)(k1 + kExponentBias) & 0x7ff) << 52);
  const V s2 = (V)(((M)(k2 + kExponentBias) & 0x7ff) << 52);
  return (p * s1) * s2;
}

// log(1 − x) for x in [0, 1 − 2⁻⁵³], relative error a few ulp also for tiny x (the
// rounding of 1 − x is added back to first order, as log1p does).
PHOSPHOR_LANES_INLINE V log_one_minus(V x) {
  using namespace detail;
  const V u = 1.0 - x;
  // The rounding of 1 − x, added back to first order. (Dividing it by u as log1p does
  // changes the result by at most |correction|·x/u ≤ 2⁻⁵⁴·x relative: nothing.)
  const V correction = -x - (u - 1.0);
  const M bits = (M)u;
  // u ≥ 2⁻⁵³ is normal and positive: its biased exponent, as a double, through 2⁵².
  V k = (V)(((U)bits >> 52) | (U)splat(kTwo52)) - kExponentBias;
  V m = (V)((bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL);  // [1, 2)
  const M big = m > std::numbers::sqrt2;
  m = select(big, m * 0.5, m);  // [√½, √2)
  k = select(big, k + 1.0, k);
  const V f = m - 1.0;           // exact
  const V s = f / (2.0 + f);     // log m = 2·atanh(s), |s| ≤ 0.1716
  const V z = s * s, z2 = z * z, z4 = z2 * z2;  // Estrin's scheme, as in exp_nonpositive()
  const V r = z * (((kLogR[0] + kLogR[1] * z) + z2 * (kLogR[2] + kLogR[3] * z)) +
                   z4 * ((kLogR[4] + kLogR[5] * z) + z2 * kLogR[6]));
  const V log_m = 2.0 * s + s * r;
  return k * kLn2Hi + (log_m + (k * kLn2Lo + correction));
}

// acos(c) in radians, c clamped to [−1, 1] (NaN stays NaN), relative error a few ulp:
// asin on t = |c| ≤ ½, through acos |c| = 2·asin √((1 − |c|)/2) above ½, and
// acos c = π − acos |c| for c < 0.
PHOSPHOR_LANES_INLINE V acos(V c) {
  using namespace detail;
  const V x = vmin(vmax(c, splat(-1.0)), splat(1.0));
  const V ax = vabs(x);
  const M high = ax > 0.5;
  const V t = select(high, vsqrt((1.0 - ax) * 0.5), ax);
  // asin t = t + t·z·P(z)/Q(z), z = t² ≤ ¼ (the rational form of fdlibm's e_asin.c).
  const V z = t * t;
  const V p = z * (kAsinP[0] + z * (kAsinP[1] + z * (kAsinP[2] + z * (kAsinP[3] + z * (kAsinP[4] + z * kAsinP[5])))));
  const V q = 1.0 + z * (kAsinQ[0] + z * (kAsinQ[1] + z * (kAsinQ[2] + z * kAsinQ[3])));
  const V a = t + t * (p / q);
  const V positive = select(high, 2.0 * a, std::numbers::pi / 2 - a);
  const V negative = select(high, std::numbers::pi - 2.0 * a, std::numbers::pi / 2 + a);
  return select(c == c, select(x < 0.0, negative, positive), c);
}

// acos(c) in degrees for c in [0, 1] (clamped; NaN gives 90°), absolute error ~1e-14°.
PHOSPHOR_LANES_INLINE V acos_degrees(V c) {
  return acos(vmin(vmax(c, splat(0.0)), splat(1.0))) * (180.0 / std::numbers::pi);
}

// atan2(y, x) in radians, relative error a few ulp, with libm's signs and special values:
// ±0 and ±π for zero y (by the sign of x, −0 counting as negative), ±π/2 for zero x,
// ±π/4 and ±3π/4 for two infinities, NaN if either is NaN. The ratio of the smaller to
// the larger magnitude t ∈ [0, 1] is folded to |t'| ≤ tan(π/8) through
// atan t = π/4 + atan((t − 1)/(t + 1)), then fdlibm's s_atan.c polynomial.
PHOSPHOR_LANES_INLINE V atan2(V y, V x) {
  using namespace detail;
  const V ay = vabs(y), ax = vabs(x);
  const M swap = ay > ax;
  const V num = select(swap, ax, ay), den = select(swap, ay, ax);
  // 0/0 and ∞/∞ are the only ratios that are not already right: 0 and 1.
  const M both_infinite = num == __builtin_inf();
  const V ratio = select(both_infinite, splat(1.0), num) / select(both_infinite | (den == 0.0), splat(1.0), den);
  const M fold = ratio > 0.41421356237309503;
  const V t = select(fold, (ratio - 1.0) / (ratio + 1.0), ratio);
  const V z = t * t, w = z * z;
  const V odd = z * (kAtan[0] + w * (kAtan[2] + w * (kAtan[4] + w * (kAtan[6] + w * (kAtan[8] + w * kAtan[10])))));
  const V even = w * (kAtan[1] + w * (kAtan[3] + w * (kAtan[5] + w * (kAtan[7] + w * kAtan[9]))));
  const V tail = t * (odd + even);
  V angle = select(fold, kQuarterPiHi - ((tail - kQuarterPiLo) - t), t - tail);  // atan of the ratio, in [0, π/4]
  angle = select(swap, kHalfPiHi - (angle - kHalfPiLo), angle);
  const M x_negative = (M)x < 0;  // the sign bit: −0 too
  angle = select(x_negative, kPiHi - (angle - kPiLo), angle);
  angle = select((M)y < 0, -angle, angle);
  return select((x == x) & (y == y), angle, x + y);
}

// cosⁿφ from x = 1 − cos φ (≥ 0) as exp(n·log(1 − x)); 0 where cos φ ≤ 0 or the result
// is below the smallest double, 1 for n = 0 (where cos φ > 0).
PHOSPHOR_LANES_INLINE V cos_power(V x, double n) {
  const M positive = x < 1.0;
  if (n == 0.0) return select(positive, splat(1.0), splat(0.0));
  // log(1 − x) ≤ −x, so n·x > 745 already means the result is below the smallest double.
  const M live = positive & (n * x <= 745.0);
  if (!any(live)) return splat(0.0);
  const V e = n * log_one_minus(select(live, x, splat(0.5)));
  const M representable = live & (e >= -745.0);
  return select(representable, exp_nonpositive(vmax(e, splat(-745.0))), splat(0.0));
}

// The unpolarised Fresnel reflectance of a dielectric of index `ior` seen from air:
// ½(r_s² + r_p²) with r_s = (c − η·c_t)/(c + η·c_t), r_p = (c_t − η·c)/(c_t + η·c), over
// the common denominator (one division instead of two, and 1/η² once per call).
PHOSPHOR_LANES_INLINE V fresnel_dielectric(V c, double ior) {
  c = vmin(vmax(c, splat(0.0)), splat(1.0));
  const V sin_t2 = (1.0 - c * c) * (1.0 / (ior * ior));
  const M total = sin_t2 >= 1.0;
  const V ct = vsqrt(vmax(1.0 - sin_t2, splat(0.0)));
  const V s_num = c - ior * ct, s_den = c + ior * ct;
  const V p_num = ct - ior * c, p_den = ct + ior * c;
  const V s_den2 = s_den * s_den, p_den2 = p_den * p_den;
  // At c = 0 both numerators square to their denominators, so f is exactly 1.
  const V f = 0.5 * (((s_num * s_num) * p_den2 + (p_num * p_num) * s_den2) / (s_den2 * p_den2));
  const M finite = (f - f) == 0.0;  // NaN and ±inf give NaN; c = 0 and ct = 0 cannot both hold for ior > 1
  return select(total | ~finite, splat(1.0), f);
}

}  // namespace phosphor::shade::simd

#pragma GCC diagnostic pop
