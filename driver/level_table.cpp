#include "driver/level_table.h"

#include <algorithm>
#include <cmath>

#include "driver/error.h"
#include "driver/limits.h"
#include "io/srgb.h"  // header-only: the one sRGB curve

namespace phosphor {

std::string to_string(LevelSpacing spacing) {
  switch (spacing) {
    case LevelSpacing::kLinear: return "linear";
    case LevelSpacing::kLogarithmic: return "logarithmic";
    case LevelSpacing::kSrgb: return "srgb";
    case LevelSpacing::kTable: return "table";
  }
  return "unknown";
}

namespace {
void check_level_count(int levels) {
  if (levels < kMinLevels || levels > kMaxLevels) {
    throw Error(ErrorCode::kInvalidInput,
                "level count " + std::to_string(levels) + " is outside " +
                    std::to_string(kMinLevels) + ".." + std::to_string(kMaxLevels) +
                    "; choose a level count in that range");
  }
}
}  // namespace

LevelTable LevelTable::linear(int levels, double min_intensity) {
  check_level_count(levels);
  if (!(min_intensity >= 0.0 && min_intensity < 1.0)) {
    throw Error(ErrorCode::kInvalidInput,
                "minimum intensity I_0 = " + std::to_string(min_intensity) +
                    " must be in [0, 1) for linear spacing");
  }
  std::vector<double> table(levels);
  const int n = levels - 1;
  for (int k = 0; k <= n; ++k) table[k] = min_intensity + (1.0 - min_intensity) * k / n;
  table[n] = 1.0;
  return LevelTable(std::move(table), LevelSpacing::kLinear);
}

LevelTable LevelTable::logarithmic(int levels, double min_intensity) {
  check_level_count(levels);
  if (!(min_intensity > 0.0 && min_intensity < 1.0)) {
    throw Error(ErrorCode::kInvalidInput,
                "minimum intensity I_0 = " + std::to_string(min_intensity) +
                    " must be in (0, 1) for logarithmic spacing (a CRT's is about 0.005-0.025)");
  }
  std::vector<double> table(levels);
  const int n = levels - 1;
  // r^k = exp(k·ln(1/I_0)/n): computed from the exponent, not by repeated products,
  // so I_n is exactly 1 and no rounding accumulates across 255 steps.
  const double log_ratio = std::log(1.0 / min_intensity) / n;
  for (int k = 0; k <= n; ++k) table[k] = min_intensity * std::exp(log_ratio * k);
  table[0] = min_intensity;
  table[n] = 1.0;
  return LevelTable(std::move(table), LevelSpacing::kLogarithmic);
}

LevelTable LevelTable::srgb(int levels) {
  check_level_count(levels);
  std::vector<double> table(levels);
  const int n = levels - 1;
  for (int k = 0; k <= n; ++k) table[k] = srgb_to_linear(static_cast<double>(k) / n);
  table[n] = 1.0;
  return LevelTable(std::move(table), LevelSpacing::kSrgb);
}

LevelTable LevelTable::from_table(std::vector<double> intensities) {
  check_level_count(static_cast<int>(intensities.size()));
  for (size_t k = 0; k < intensities.size(); ++k) {
    const double v = intensities[k];
    if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
      throw Error(ErrorCode::kInvalidInput, "level table entry " + std::to_string(k) + " = " +
                                                std::to_string(v) +
                                                " must be a finite intensity in [0, 1]");
    }
    if (k > 0 && !(v > intensities[k - 1])) {
      throw Error(ErrorCode::kInvalidInput,
                  "level table entry " + std::to_string(k) +
                      " is not greater than the one before; intensities must strictly increase");
    }
  }
  return LevelTable(std::move(intensities), LevelSpacing::kTable);
}

int LevelTable::floor_level(double intensity) const {
  auto it = std::upper_bound(intensity_.begin(), intensity_.end(), intensity);
  if (it == intensity_.begin()) return 0;
  return static_cast<int>(it - intensity_.begin()) - 1;
}

int LevelTable::nearest(double intensity) const {
  const int k = floor_level(intensity);
  if (k + 1 < levels() && intensity - intensity_[k] > intensity_[k + 1] - intensity) return k + 1;
  return k;
}

}  // namespace phosphor
