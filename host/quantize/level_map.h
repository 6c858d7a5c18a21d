// LevelMap: where a linear intensity falls between a display's levels. Every quantizer
// asks the same question per pixel — which two levels bracket I, and how far between
// them is it — so this answers it with a table lookup instead of a search.
#pragma once

#include <cstdint>
#include <vector>

#include "driver/level_table.h"

namespace phosphor::quantize {

class LevelMap {
 public:
  explicit LevelMap(const LevelTable& levels);

  int levels() const { return static_cast<int>(intensity_.size()); }
  float intensity(int k) const { return intensity_[k]; }
  float min_intensity() const { return intensity_.front(); }
  float max_intensity() const { return intensity_.back(); }

  // Saturates v to [I_0, I_{L-1}], then finds k in 0..L-2 and f in [0, 1] with
  // v = I_k + f·(I_{k+1} - I_k), in linear light. At v = I_{L-1}: k = L-2, f = 1.
  void bracket(float v, int& k, float& f) const {
    if (!(v > intensity_.front())) v = intensity_.front();  // also catches NaN
    if (v > intensity_.back()) v = intensity_.back();
    int bin = static_cast<int>((v - intensity_.front()) * bin_scale_);
    if (bin >= kBins) bin = kBins - 1;
    int level = first_level_[bin];
    while (level < top_ - 1 && intensity_[level + 1] <= v) ++level;
    k = level;
    f = (v - intensity_[level]) * inverse_step_[level];
    if (f > 1.0f) f = 1.0f;
  }

  // The level nearest to v in linear light (v saturated first).
  int nearest(float v) const {
    int k;
    float f;
    bracket(v, k, f);
    return f >= 0.5f ? k + 1 : k;
  }

 private:
  static constexpr int kBins = 4096;
  std::vector<float> intensity_;
  std::vector<float> inverse_step_;
  std::vector<uint8_t> first_level_;  // per bin: the highest k <= L-2 with I_k <= bin start
  float bin_scale_ = 0;
  int top_ = 0;  // L - 1
};

}  // namespace phosphor::quantize
