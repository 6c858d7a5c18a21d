// Stiff and extreme cases of the quantizer and level tables, run over every method in the
// registry (a method added later is covered without touching this file).
#include <algorithm>
#include <cmath>
#include <limits>

#include "driver/error.h"
#include "driver/level_table.h"
#include "host/metrics/error_metrics.h"
#include "host/quantize/quantizer.h"
#include "tests/stability/stability_case.h"

namespace phosphor::stability {

namespace {

// A horizontal ramp over [lo, hi] in linear light, constant down each column.
Frame<float> ramp(int w, int h, double lo, double hi) {
  Frame<float> f(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) f.at(x, y) = static_cast<float>(lo + (hi - lo) * (x + 0.5) / w);
  }
  return f;
}

Frame<float> flat(int w, int h, float v) { return Frame<float>(w, h, 1, v); }

// A method's output and what it is compared with: the input itself, or for a
// resolution-expanding method (Method::expand = n) the input replicated n× (what its cells
// stand for), as `phosphor render` and `phosphor report` compare them.
struct MethodRun {
  LevelFrame levels;
  Frame<float> reference;
  bool levels_valid = true;
};

MethodRun run_method(const quantize::Method& m, const Frame<float>& f, const LevelTable& t) {
  MethodRun r;
  quantize::check_input(f, t);
  r.levels = m.run(f, t, quantize::Options{});
  r.reference = m.expand > 1 ? quantize::expand_nearest(f, m.expand) : f;
  r.levels_valid = r.levels.width() == r.reference.width() && r.levels.height() == r.reference.height();
  for (uint8_t k : r.levels.samples()) r.levels_valid = r.levels_valid && k < t.levels();
  return r;
}

struct Quantized {
  bool levels_valid = true;
  double bias = 0;  // mean displayed − mean original (saturated to the table's range), linear
};

Quantized quantize_with(const quantize::Method& m, const Frame<float>& f, const LevelTable& t) {
  const MethodRun r = run_method(m, f, t);
  Quantized q;
  q.levels_valid = r.levels_valid;
  if (!q.levels_valid) return q;
  q.bias = metrics::tone_bias(r.reference, metrics::displayed_intensity(r.levels, t), t).value;
  return q;
}

// Mean displayed intensity over columns [x0, x1) of the reference's coordinates.
double mean_intensity(const LevelFrame& levels, const LevelTable& t, int x0, int x1) {
  double sum = 0;
  for (int y = 0; y < levels.height(); ++y) {
    for (int x = x0; x < x1; ++x) sum += t[levels.at(x, y)];
  }
  return sum / (static_cast<double>(x1 - x0) * levels.height());
}

// The largest step between neighbouring levels: the tone bounds below are fractions of it.
double largest_step(const LevelTable& t) {
  double s = 0;
  for (int k = 1; k < t.levels(); ++k) s = std::max(s, t[k] - t[k - 1]);
  return s;
}

// Every method on a ramp over the table's range: levels valid, |tone bias| within a
// fraction of the largest level step.
void ramp_tone(Checker& c, const LevelTable& t, const std::string& what, double fraction, double& worst) {
  const Frame<float> f = ramp(512, 8, t.min_intensity(), t.max_intensity());
  for (const auto& m : quantize::methods()) {
    const Quantized q = quantize_with(m, f, t);
    c.require(q.levels_valid, m.name + " " + what + ": level outside 0..L-1");
    const double rel = std::abs(q.bias) / largest_step(t);
    worst = std::max(worst, rel);
    c.require(rel <= fraction, m.name + " " + what + ": |tone bias| " + fmt(std::abs(q.bias)) + " = " +
                                   fmt(rel) + " of a level step");
  }
}

const int kLevelCounts[] = {2, 3, 4, 5, 8, 16, 17, 32, 64, 128, 255, 256};

Outcome level_counts() {
  Checker c;
  double worst = 0;
  for (int L : kLevelCounts) ramp_tone(c, LevelTable::linear(L), "L=" + std::to_string(L), 0.05, worst);
  c.note("largest |tone bias| " + fmt(worst) + " of a level step, " + std::to_string(quantize::methods().size()) +
         " method(s), " + std::to_string(std::size(kLevelCounts)) + " level counts");
  return c.outcome();
}

Outcome min_intensity() {
  Checker c;
  double worst = 0;
  for (double i0 : {1e-6, 1e-4, 1e-3, 0.01, 0.1, 0.5}) {
    for (int L : {2, 4, 16, 256}) {
      const LevelTable t = LevelTable::logarithmic(L, i0);
      c.require(t[0] == i0 && t[L - 1] == 1.0, "log table I_0 or I_n not exact");
      const double ratio = std::pow(1.0 / i0, 1.0 / (L - 1));
      for (int k = 1; k < L; ++k) {
        c.require(t[k] > t[k - 1] && std::isfinite(t[k]), "log table not increasing");
        c.require(std::abs(t[k] / t[k - 1] / ratio - 1) <= 1e-12, "log table ratio drifts at k=" + std::to_string(k));
      }
      ramp_tone(c, t, "log L=" + std::to_string(L) + " I_0=" + fmt(i0), 0.05, worst);
      ramp_tone(c, LevelTable::linear(L, i0), "linear L=" + std::to_string(L) + " I_0=" + fmt(i0), 0.05, worst);
    }
  }
  c.note("log tables exact at both ends, ratio constant to 1e-12; largest |tone bias| " + fmt(worst) +
         " of a level step");
  return c.outcome();
}

LevelTable gamma_table(int L, double gamma) {
  std::vector<double> t(L);
  for (int k = 0; k < L; ++k) t[k] = std::pow(static_cast<double>(k) / (L - 1), gamma);
  return LevelTable::from_table(t);
}

Outcome gamma_range() {
  Checker c;
  double worst = 0;
  for (double g : {1.0, 1.8, 2.2, 2.5, 3.0, 3.5}) {
    for (int L : {2, 4, 16, 32, 256}) ramp_tone(c, gamma_table(L, g), "γ=" + fmt(g) + " L=" + std::to_string(L), 0.05, worst);
  }
  c.note("I_k = (k/n)^γ tables valid; largest |tone bias| " + fmt(worst) + " of a level step");
  return c.outcome();
}

Outcome level_boundaries() {
  Checker c;
  size_t frames = 0, collapsed = 0;
  std::vector<std::pair<std::string, LevelTable>> tables;
  for (int L : {2, 4, 16, 256}) {
    tables.emplace_back("linear L=" + std::to_string(L), LevelTable::linear(L));
    tables.emplace_back("log L=" + std::to_string(L), LevelTable::logarithmic(L, 0.01));
    tables.emplace_back("γ=2.2 L=" + std::to_string(L), gamma_table(L, 2.2));
  }
  for (const auto& [name, t] : tables) {
    for (int k = 0; k < t.levels(); k += (k < 4 || k + 4 >= t.levels()) ? 1 : 7) {
      // Every level of the small tables; the ends and every 7th of the 256-level ones.
      // The frame holds float; the table is double. The float nearest I_k is the input.
      const Frame<float> f = flat(16, 16, static_cast<float>(t[k]));
      for (const auto& m : quantize::methods()) {
        const LevelFrame levels = run_method(m, f, t).levels;
        const bool all_k = std::all_of(levels.samples().begin(), levels.samples().end(),
                                       [&](uint8_t v) { return v == k; });
        // Error diffusion runs in 16.16 fixed point: levels closer than 2^-16 are one
        // value to it, and any of them is the right answer (tone within 2^-16).
        const bool fixed_point_equal =
            m.family == "error-diffusion" &&
            std::all_of(levels.samples().begin(), levels.samples().end(),
                        [&](uint8_t v) { return std::abs(t[v] - t[k]) <= 1.0 / 65536; });
        c.require(all_k || fixed_point_equal, m.name + " " + name + ": flat I_" + std::to_string(k) +
                                                  " did not give level " + std::to_string(k) + " everywhere");
        collapsed += !all_k && fixed_point_equal;
        ++frames;
      }
    }
  }
  c.note(std::to_string(frames) + " flat frames at I_k (linear, log, γ 2.2; L 2..256): exactly k, except " +
         std::to_string(collapsed) + " error-diffusion frames at levels closer than 2^-16 to the next, which "
         "give a level within 2^-16 of I_k");
  return c.outcome();
}

Outcome saturation() {
  Checker c;
  const float inf_like = 1e30f;
  size_t frames = 0;
  double worst_leak = 0;
  for (int L : {2, 4, 16, 256}) {
    for (double i0 : {0.0, 0.05, -1.0}) {
      // -1 stands for the γ = 2.2 table, whose first steps are below 2^-16.
      const LevelTable t = i0 >= 0 ? LevelTable::linear(L, i0) : gamma_table(L, 2.2);
      for (const auto& m : quantize::methods()) {
        for (float v : {0.0f, static_cast<float>(t.min_intensity()), -0.0f, 1.0f, 2.0f, inf_like}) {
          const LevelFrame levels = run_method(m, flat(64, 32, v), t).levels;
          const int want = v >= 1.0f ? L - 1 : 0;
          const bool ok = std::all_of(levels.samples().begin(), levels.samples().end(),
                                      [&](uint8_t k) { return k == want; });
          c.require(ok, m.name + " L=" + std::to_string(L) + ": flat " + fmt(v) + " not all level " +
                            std::to_string(want));
          ++frames;
        }
        // Runaway check: a saturated block must not leak error into its neighbour. Left
        // half 1e30 (shown as white), right half mid-grey: the right half's tone must
        // match the same grey quantized on its own.
        Frame<float> half = flat(128, 32, static_cast<float>(0.5 * (t.min_intensity() + 1.0)));
        for (int y = 0; y < 32; ++y)
          for (int x = 0; x < 64; ++x) half.at(x, y) = inf_like;
        const MethodRun mixed = run_method(m, half, t);
        const MethodRun alone = run_method(m, flat(64, 32, half.at(127, 0)), t);
        // The 8 columns next to the boundary are left out: a halftone cell or block that
        // straddles it rightly shows both sides. Runaway error would reach further.
        const int n = m.expand, right = mixed.levels.width(), width = alone.levels.width();
        const double leak = std::abs(mean_intensity(mixed.levels, t, right - (64 - 8) * n, right) -
                                     mean_intensity(alone.levels, t, 8 * n, width)) /
                            largest_step(t);
        worst_leak = std::max(worst_leak, leak);
        c.require(leak <= 0.05, m.name + " L=" + std::to_string(L) + ": saturated block shifts its neighbour's tone by " +
                                    fmt(leak) + " of a level step");
      }
    }
  }
  c.note(std::to_string(frames) + " saturated flat frames exact; a 1e30 block shifts its neighbour by ≤ " +
         fmt(worst_leak) + " of a level step");
  return c.outcome();
}

Outcome non_finite_pixels() {
  Checker c;
  const LevelTable t = LevelTable::linear(4);
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    Frame<float> f = flat(8, 8, 0.5f);
    f.at(3, 5) = bad;
    try {
      quantize::check_input(f, t);
      c.require(false, fmt(bad) + " pixel accepted");
    } catch (const Error& e) {
      c.require(std::string(e.what()).find("(3, 5)") != std::string::npos, "error does not name the pixel");
    }
  }
  c.note("NaN, +inf, -inf pixels refused, naming pixel (3, 5)");
  return c.outcome();
}

}  // namespace

std::vector<Case> quantizer_cases() {
  return {
      {"LevelCount2To256", "L from 2 to 256 (linear levels), every method",
       "levels in 0..L−1; |tone bias| on a ramp ≤ 0.05 of a level step", level_counts},
      {"MinIntensity1em6To0p5", "I_0 from 10⁻⁶ to 0.5 (logarithmic and linear levels), every method",
       "log tables: I_0 and I_n exact, ratio constant to 1e-12; |tone bias| ≤ 0.05 of a level step", min_intensity},
      {"Gamma1To3p5", "γ from 1 to 3.5 (I_k = (k/n)^γ), every method",
       "valid table; |tone bias| ≤ 0.05 of a level step", gamma_range},
      {"FlatAtLevelBoundaries", "flat images exactly at level boundaries, every method",
       "every pixel of a flat I_k frame is level k (16.16 fixed-point error diffusion: a level within 2^-16 of I_k)", level_boundaries},
      {"SaturatedBlackWhite", "saturated black and white (and 2, 1e30, below I_0; linear, I_0 = 0.05 and γ 2.2 tables), every method",
       "flat frames give exactly level 0 / L−1; a 1e30 block moves its neighbour's tone (8 px from the edge on) by ≤ 0.05 of a step (no runaway error)",
       saturation},
      {"NonFinitePixels", "NaN and infinity in a frame given to the quantizer",
       "clear error naming the pixel", non_finite_pixels},
  };
}

}  // namespace phosphor::stability
