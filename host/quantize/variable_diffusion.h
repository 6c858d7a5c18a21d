// Variable-coefficient error diffusion, serpentine, three neighbours (right, down-left,
// down in scan direction) whose weights depend on the input tone:
// - Ostromoukhov, "A Simple and Efficient Error-Diffusion Algorithm", SIGGRAPH 2001: the
//   published 256-entry coefficient table (symmetric about mid-grey).
// - Zhou & Fang, "Improving Mid-tone Quality of Variable-Coefficient Error Diffusion
//   Using Threshold Modulation", SIGGRAPH 2003: their key-level coefficients, linearly
//   interpolated, plus a threshold raised by a tone-dependent random amount
//   (T = ½ + ½·r·m(tone), r uniform in [0, 1), m from their key-level strengths).
// Multilevel: the tone is the input's position f between its two bracketing levels in
// linear light, and the decision is made within the bracket of the corrected value.
#pragma once

#include <cstdint>

#include "driver/frame.h"
#include "driver/level_frame.h"
#include "driver/level_table.h"

namespace phosphor::quantize {

enum class VariableDiffusion { kOstromoukhov, kZhouFang };

// Weights (right, down-left, down) for tone index 0..255, summing to 1.
struct VariableWeights {
  float right, down_left, down;
};
VariableWeights variable_weights(VariableDiffusion method, int tone);
// Zhou–Fang threshold modulation strength m for tone index 0..255, in [0, 1].
float zhou_fang_strength(int tone);

LevelFrame variable_diffusion(const Frame<float>& linear, const LevelTable& levels, VariableDiffusion method,
                              uint64_t seed);

}  // namespace phosphor::quantize
