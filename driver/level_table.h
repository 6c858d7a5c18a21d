// LevelTable: the linear intensity I_k (0..1, relative to the display's peak) of each
// level k a display can show. The quantizer places its thresholds with it, the display
// model emits it, and report.json prints it.
#pragma once

#include <string>
#include <vector>

namespace phosphor {

enum class LevelSpacing { kLinear, kLogarithmic, kSrgb, kTable };

std::string to_string(LevelSpacing spacing);

class LevelTable {
 public:
  LevelTable() = default;

  // I_k = I_0 + (1 - I_0)·k/n, n = L - 1.
  static LevelTable linear(int levels, double min_intensity = 0.0);
  // The seed's logarithmic spacing: I_k = I_0·r^k with r = (1/I_0)^(1/n), so I_n = 1.
  static LevelTable logarithmic(int levels, double min_intensity);
  // A panel fed sRGB-encoded codes: I_k = sRGB⁻¹(k/n), the IEC 61966-2-1 curve (most
  // colour LCD/OLED panels accept their codes this way).
  static LevelTable srgb(int levels);
  // A user table; must be strictly increasing within [0, 1].
  static LevelTable from_table(std::vector<double> intensities);

  int levels() const { return static_cast<int>(intensity_.size()); }
  double operator[](int k) const { return intensity_[k]; }
  const std::vector<double>& intensities() const { return intensity_; }
  LevelSpacing spacing() const { return spacing_; }
  double min_intensity() const { return intensity_.front(); }
  double max_intensity() const { return intensity_.back(); }

  // The level whose intensity is nearest to `intensity` (linear light).
  int nearest(double intensity) const;
  // The highest level k with I_k <= intensity (0 when below I_0).
  int floor_level(double intensity) const;

  bool operator==(const LevelTable&) const = default;

 private:
  LevelTable(std::vector<double> intensities, LevelSpacing spacing)
      : intensity_(std::move(intensities)), spacing_(spacing) {}
  std::vector<double> intensity_;
  LevelSpacing spacing_ = LevelSpacing::kLinear;
};

}  // namespace phosphor
