#include "driver/storage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "driver/display_spec.h"
#include "driver/error.h"

namespace phosphor {

std::string to_string(IntensityFormat format) {
  return format == IntensityFormat::kFixedPoint ? "fixed-point" : "float32";
}

double grid_gain(const GridVoltage& grid) {
  if (grid.gain > 0.0) return grid.gain;
  return std::pow(1.0 - grid.cutoff, -grid.gamma);
}

double grid_voltage_for(const GridVoltage& grid, double intensity) {
  if (!(intensity > 0.0)) return grid.cutoff;
  return grid.cutoff + std::pow(intensity / grid_gain(grid), 1.0 / grid.gamma);
}

double intensity_for_voltage(const GridVoltage& grid, double voltage) {
  if (!(voltage > grid.cutoff)) return 0.0;
  return grid_gain(grid) * std::pow(voltage - grid.cutoff, grid.gamma);
}

namespace {

double full_scale(int bits) { return std::ldexp(1.0, bits) - 1.0; }

uint32_t float_bits(double intensity) {
  const float f = static_cast<float>(intensity);
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// Code of intensity I for a fixed-point or DAC width of `bits` (the parameter being
// checked may differ from the spec's when searching for the width that would work).
uint32_t code_for(const DisplaySpec& spec, int level, int bits) {
  const double intensity = spec.levels[level];
  switch (spec.storage) {
    case StorageMode::kLevelNumber: return static_cast<uint32_t>(level);
    case StorageMode::kIntensity:
      if (spec.intensity.format == IntensityFormat::kFloat32) return float_bits(intensity);
      return static_cast<uint32_t>(std::llround(intensity * full_scale(bits)));
    case StorageMode::kGridVoltage: {
      const double v = std::clamp(grid_voltage_for(spec.grid, intensity), 0.0, 1.0);
      return static_cast<uint32_t>(std::llround(v * full_scale(bits)));
    }
  }
  return 0;
}

int mode_bits(const DisplaySpec& spec) {
  switch (spec.storage) {
    case StorageMode::kLevelNumber: return 0;
    case StorageMode::kIntensity: return spec.intensity.bits;
    case StorageMode::kGridVoltage: return spec.grid.dac_bits;
  }
  return 0;
}

bool distinct_at(const DisplaySpec& spec, int bits) {
  uint32_t prev = code_for(spec, 0, bits);
  for (int k = 1; k < spec.level_count(); ++k) {
    const uint32_t c = code_for(spec, k, bits);
    if (c <= prev) return false;
    prev = c;
  }
  return true;
}

}  // namespace

uint32_t stored_code(const DisplaySpec& spec, int level) {
  return code_for(spec, level, mode_bits(spec));
}

int stored_bits(const DisplaySpec& spec) {
  if (spec.is_colour()) {
    int bits = 0;
    for (const ColourComponent& c : spec.components) bits = std::max(bits, c.shift + c.bits);
    return bits;
  }
  switch (spec.storage) {
    case StorageMode::kLevelNumber: {
      int bits = 1;
      while ((1 << bits) < spec.level_count()) ++bits;
      return bits;
    }
    case StorageMode::kIntensity:
      return spec.intensity.format == IntensityFormat::kFloat32 ? 32 : spec.intensity.bits;
    case StorageMode::kGridVoltage: return spec.grid.dac_bits;
  }
  return 0;
}

std::vector<uint32_t> stored_values(const DisplaySpec& spec) {
  const int bits = mode_bits(spec);
  std::vector<uint32_t> codes(spec.level_count());
  for (int k = 0; k < spec.level_count(); ++k) {
    codes[k] = code_for(spec, k, bits);
    if (k == 0 || codes[k] > codes[k - 1]) continue;
    const std::string where = "display '" + spec.name + "'";
    std::string msg = where + ": levels " + std::to_string(k - 1) + " and " + std::to_string(k) +
                      " (I = " + std::to_string(spec.levels[k - 1]) + ", " +
                      std::to_string(spec.levels[k]) + ") both store code " +
                      std::to_string(codes[k]) + " under " + to_string(spec.storage) + " storage";
    const bool fixed = spec.storage == StorageMode::kIntensity &&
                       spec.intensity.format == IntensityFormat::kFixedPoint;
    const char* param = fixed ? "intensity.bits" : "grid.dac_bits";
    const int max_bits = fixed ? 32 : 16;
    int need = 0;
    if (spec.storage != StorageMode::kLevelNumber && !(spec.storage == StorageMode::kIntensity && !fixed)) {
      for (int b = bits + 1; b <= max_bits && !need; ++b) {
        if (distinct_at(spec, b)) need = b;
      }
    }
    if (need) {
      msg += " with " + std::to_string(bits) + " bits; raise " + param + " to at least " +
             std::to_string(need) + " (and bits_per_pixel to hold it)";
    } else {
      msg += "; the levels are closer than any code width can tell apart: space them further";
    }
    throw Error(ErrorCode::kInvalidInput, msg);
  }
  return codes;
}

double intensity_of_stored(const DisplaySpec& spec, uint32_t value) {
  switch (spec.storage) {
    case StorageMode::kLevelNumber:
      if (value >= static_cast<uint32_t>(spec.level_count())) {
        throw Error(ErrorCode::kInvalidInput,
                    "stored value " + std::to_string(value) + " is past the lookup table of display '" +
                        spec.name + "' (" + std::to_string(spec.level_count()) + " entries)");
      }
      return spec.levels[static_cast<int>(value)];
    case StorageMode::kIntensity:
      if (spec.intensity.format == IntensityFormat::kFloat32) {
        float f;
        std::memcpy(&f, &value, sizeof f);
        if (!std::isfinite(f) || f < 0.0f) {
          throw Error(ErrorCode::kInvalidInput,
                      "stored float32 " + std::to_string(value) + " of display '" + spec.name +
                          "' is not a finite intensity >= 0");
        }
        return f;
      }
      return value / full_scale(spec.intensity.bits);
    case StorageMode::kGridVoltage:
      return intensity_for_voltage(spec.grid, value / full_scale(spec.grid.dac_bits));
  }
  return 0.0;
}

std::vector<float> shown_level_light(const DisplaySpec& spec, int channel) {
  if (spec.is_colour()) {
    // A colour display stores each component's level number (validate() insists): the
    // component's own table is its light.
    const LevelTable& table = spec.components.at(static_cast<size_t>(channel)).levels;
    std::vector<float> light(table.levels());
    for (int k = 0; k < table.levels(); ++k) light[k] = static_cast<float>(table[k]);
    return light;
  }
  if (channel != 0) {
    throw Error(ErrorCode::kInternal, "channel " + std::to_string(channel) + " of monochrome display '" +
                                          spec.name + "'");
  }
  const std::vector<uint32_t> codes = stored_values(spec);
  std::vector<float> light(codes.size());
  for (size_t k = 0; k < codes.size(); ++k) light[k] = static_cast<float>(intensity_of_stored(spec, codes[k]));
  return light;
}

int nearest_level_of_stored(const DisplaySpec& spec, uint32_t value) {
  if (spec.storage == StorageMode::kLevelNumber) {
    intensity_of_stored(spec, value);  // range check
    return static_cast<int>(value);
  }
  return spec.levels.nearest(intensity_of_stored(spec, value));
}

std::string describe_stored(const DisplaySpec& spec, uint32_t value) {
  char buf[128];
  switch (spec.storage) {
    case StorageMode::kLevelNumber:
      std::snprintf(buf, sizeof buf, "LUT index %u", value);
      break;
    case StorageMode::kIntensity:
      if (spec.intensity.format == IntensityFormat::kFloat32) {
        float f;
        std::memcpy(&f, &value, sizeof f);
        std::snprintf(buf, sizeof buf, "float32 0x%08x (%.6g)", value, static_cast<double>(f));
      } else {
        std::snprintf(buf, sizeof buf, "fixed-point 0x%x (%.6g)", value,
                      value / full_scale(spec.intensity.bits));
      }
      break;
    case StorageMode::kGridVoltage:
      std::snprintf(buf, sizeof buf, "grid voltage %.5g of full scale (DAC code %u of %.0f)",
                    value / full_scale(spec.grid.dac_bits), value, full_scale(spec.grid.dac_bits));
      break;
  }
  return buf;
}

}  // namespace phosphor
