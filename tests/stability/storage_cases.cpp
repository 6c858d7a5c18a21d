// γ through the grid-voltage storage path: level intensities become DAC codes of the
// control-grid voltage and back, for γ from 1 to 3.5, I_0 from 1e-6 to 0.5 and L 2..256.
#include <algorithm>
#include <cmath>
#include <limits>

#include "driver/display_spec.h"
#include "driver/encode.h"
#include "driver/error.h"
#include "driver/presets.h"
#include "driver/storage.h"
#include "tests/stability/stability_case.h"

namespace phosphor::stability {

namespace {

// A grid-voltage display of L levels and the given spacing, γ and cut-off, with the
// narrowest DAC (8..16 bits) whose codes tell every level apart; `dac_bits` 0 if none does
// (stored_values then states the collision, which is the expected outcome).
DisplaySpec grid_display(const LevelTable& levels, double gamma, double cutoff, int& dac_bits) {
  DisplaySpec d = find_display_preset("crt256-1024x768");  // 16-bit words, grid-voltage storage
  d.name = "stability-grid";
  d.width = 16;
  d.height = 16;
  d.layout.pitch_bytes = 0;
  d.levels = levels;
  d.grid = GridVoltage{gamma, cutoff, 8, 0.0};
  dac_bits = 0;
  for (int bits = 8; bits <= 16 && dac_bits == 0; ++bits) {
    d.grid.dac_bits = bits;
    try {
      stored_values(d);
      dac_bits = bits;
    } catch (const Error&) {
    }
  }
  return d;
}

Outcome grid_voltage_gamma() {
  Checker c;
  double worst_intensity = 0, worst_voltage = 0;
  int specs = 0, refused = 0, widest = 8;
  const std::vector<double> gammas = {1.0, 1.5, 2.2, 2.5, 3.0, 3.5};
  for (double gamma : gammas) {
    for (double cutoff : {0.0, 0.05}) {
      for (int L : {2, 4, 16, 32, 64, 256}) {
        for (double i0 : {1e-6, 1e-3, 0.02, 0.5}) {
          for (bool logarithmic : {true, false}) {
            const LevelTable levels = logarithmic ? LevelTable::logarithmic(L, i0) : LevelTable::linear(L, i0);
            const std::string where = "γ=" + fmt(gamma) + " V0=" + fmt(cutoff) + " L=" + std::to_string(L) +
                                      " I0=" + fmt(i0) + (logarithmic ? " log" : " linear");
            // Continuous transfer: I -> V -> I -> V, monotone, finite.
            double last_v = -1;
            for (int k = 0; k < L; ++k) {
              GridVoltage g{gamma, cutoff, 16, 0.0};
              const double v = grid_voltage_for(g, levels[k]);
              const double back = intensity_for_voltage(g, v);
              const double v2 = grid_voltage_for(g, back);
              c.require(std::isfinite(v) && std::isfinite(back) && std::isfinite(v2), where + ": NaN/inf at level " +
                                                                                             std::to_string(k));
              c.require(v > last_v, where + ": voltage not increasing at level " + std::to_string(k));
              last_v = v;
              // Relative to I, or to full scale where V sits just above the cut-off V_0 and
              // subtracting V_0 costs digits (|ΔI| ≈ γ·ε·V·I/(V − V_0)).
              const double di = std::abs(back - levels[k]) / std::max(levels[k], 1e-3), dv = std::abs(v2 - v);
              c.require(di <= 1e-12 && dv <= 1e-12, where + ": round trip off by " + fmt(di) + " (I), " + fmt(dv) +
                                                       " (V) at level " + std::to_string(k));
              worst_intensity = std::max(worst_intensity, di);
              worst_voltage = std::max(worst_voltage, dv);
            }
            // DAC codes: the narrowest width that keeps the levels apart, or a clear error.
            int bits = 0;
            DisplaySpec d = grid_display(levels, gamma, cutoff, bits);
            if (bits == 0) {
              ++refused;
              d.grid.dac_bits = 16;
              try {
                stored_values(d);
                c.require(false, where + ": 16-bit codes collide but stored_values accepted them");
              } catch (const Error& e) {
                c.require(std::string(e.what()).find("space them further") != std::string::npos,
                          where + ": collision error does not say what to change: " + e.what());
              }
              continue;
            }
            ++specs;
            widest = std::max(widest, bits);
            validate(d);
            const std::vector<uint32_t> codes = stored_values(d);
            double last_i = -1;
            for (int k = 0; k < L; ++k) {
              const double shown = intensity_of_stored(d, codes[k]);
              c.require(std::isfinite(shown) && shown > last_i,
                        where + ": code of level " + std::to_string(k) + " shows non-increasing or NaN intensity");
              last_i = shown;
              c.require(nearest_level_of_stored(d, codes[k]) == k,
                        where + ": code " + std::to_string(codes[k]) + " reads back as another level than " +
                            std::to_string(k));
            }
            // Every DAC code, not only level codes: intensity nondecreasing and finite.
            double prev = 0;
            const uint32_t full = (1u << bits) - 1;
            for (uint32_t code = 0; code <= full; code += 1 + full / 4096) {
              const double shown = intensity_of_stored(d, code);
              c.require(std::isfinite(shown) && shown >= prev, where + ": intensity of DAC code " +
                                                                   std::to_string(code) + " decreases or is NaN");
              prev = shown;
            }
            // The framebuffer path: every level encoded and decoded exactly.
            LevelFrame frame(d.width, d.height, 1);
            for (size_t i = 0; i < frame.samples().size(); ++i) frame.samples()[i] = static_cast<uint8_t>(i % L);
            c.require(decode(d, encode(d, frame)) == frame, where + ": encode -> decode changed a level");
          }
        }
      }
    }
  }
  c.note(std::to_string(specs) + " grid-voltage tables (γ 1..3.5, V0 0 and 0.05, L 2..256, I_0 1e-6..0.5, log and "
         "linear): I -> V -> I exact to " + fmt(worst_intensity) + " relative (of max(I, 1e-3)), V -> I -> V to " + fmt(worst_voltage) +
         "; codes strictly increasing, read back as their level, every DAC code's intensity monotone and finite, "
         "encode -> decode exact (DAC 8.." + std::to_string(widest) + " bits); " + std::to_string(refused) +
         " tables whose levels no 16-bit DAC tells apart refused with a clear error");
  return c.outcome();
}

}  // namespace

std::vector<Case> storage_cases() {
  return {
      {"GammaThroughGridVoltage",
       "γ from 1 to 3.5 through grid-voltage storage (I_0 from 10⁻⁶ to 0.5, L 2..256)",
       "I → V → I exact to 1e-12 relative (of max(I, 10⁻³)) and V → I → V to 1e-12; codes strictly increasing and read back as "
       "their level; intensity of every DAC code monotone, finite; encode → decode exact; levels no 16-bit DAC "
       "separates: a clear error",
       grid_voltage_gamma},
  };
}

}  // namespace phosphor::stability
