#include "driver/display_spec.h"

#include "driver/error.h"
#include "driver/limits.h"

namespace phosphor {

std::string to_string(StorageMode mode) {
  switch (mode) {
    case StorageMode::kIntensity: return "intensity";
    case StorageMode::kLevelNumber: return "level";
    case StorageMode::kGridVoltage: return "grid-voltage";
  }
  return "unknown";
}

std::string to_string(BitOrder order) {
  return order == BitOrder::kMsbFirst ? "msb-first" : "lsb-first";
}

std::string to_string(MemoryOrder order) {
  switch (order) {
    case MemoryOrder::kRowMajor: return "row-major";
  }
  return "unknown";
}

void validate(const DisplaySpec& spec) {
  const std::string where = "display '" + spec.name + "'";
  check_frame_size(spec.width, spec.height, 1, where);
  if (spec.levels.levels() < kMinLevels) {
    throw Error(ErrorCode::kInvalidInput, where + ": has no level table; give 2 to 256 levels");
  }
  const int bpp = spec.layout.bits_per_pixel;
  if (bpp != 1 && bpp != 2 && bpp != 4 && bpp != 8) {
    throw Error(ErrorCode::kInvalidInput,
                where + ": bits_per_pixel " + std::to_string(bpp) + " is not 1, 2, 4 or 8");
  }
  if (spec.level_count() > (1 << bpp)) {
    throw Error(ErrorCode::kInvalidInput,
                where + ": " + std::to_string(spec.level_count()) + " levels do not fit in " +
                    std::to_string(bpp) + " bits per pixel; raise bits_per_pixel");
  }
  const long packed_row = (static_cast<long>(spec.width) * bpp + 7) / 8;
  if (spec.layout.pitch_bytes != 0 && spec.layout.pitch_bytes < packed_row) {
    throw Error(ErrorCode::kInvalidInput,
                where + ": pitch " + std::to_string(spec.layout.pitch_bytes) +
                    " bytes is shorter than a packed row (" + std::to_string(packed_row) +
                    " bytes); use 0 for packed rows or a pitch >= " + std::to_string(packed_row));
  }
  if (!(spec.peak_luminance > 0.0)) {
    throw Error(ErrorCode::kInvalidInput, where + ": peak_luminance must be > 0 cd/m²");
  }
}

}  // namespace phosphor
