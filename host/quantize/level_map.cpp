#include "host/quantize/level_map.h"

#include <algorithm>

namespace phosphor::quantize {

LevelMap::LevelMap(const LevelTable& levels) {
  const int count = levels.levels();
  top_ = count - 1;
  intensity_.resize(count);
  for (int k = 0; k < count; ++k) intensity_[k] = static_cast<float>(levels[k]);
  inverse_step_.assign(count, 0.0f);
  for (int k = 0; k + 1 < count; ++k) inverse_step_[k] = 1.0f / (intensity_[k + 1] - intensity_[k]);
  const float span = intensity_.back() - intensity_.front();
  bin_scale_ = kBins / span;
  first_level_.resize(kBins);
  int k = 0;
  for (int b = 0; b < kBins; ++b) {
    // A hair below the bin's start, so float rounding never puts the start above a value
    // that lands in this bin.
    const float start = intensity_.front() + (b - 0.01f) / bin_scale_;
    while (k < top_ - 1 && intensity_[k + 1] <= start) ++k;
    first_level_[b] = static_cast<uint8_t>(k);
  }
}

}  // namespace phosphor::quantize
