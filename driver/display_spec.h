// DisplaySpec: everything the host, the driver and the simulator must agree on about a
// limited-intensity display: its size, its levels, how a level is stored, and how the
// stored values lie in framebuffer memory.
#pragma once

#include <string>
#include <vector>

#include "driver/level_table.h"

namespace phosphor {

// The three ways the seed says intensity may be stored in the framebuffer.
enum class StorageMode {
  kIntensity,    // the intensity value I_k itself
  kLevelNumber,  // the level number k (an index into a lookup table)
  kGridVoltage,  // a value proportional to the control-grid voltage
};

std::string to_string(StorageMode mode);

enum class BitOrder { kMsbFirst, kLsbFirst };

enum class MemoryOrder {
  kRowMajor,  // rows of packed pixels, each row `pitch_bytes` long
};

std::string to_string(BitOrder order);
std::string to_string(MemoryOrder order);

struct FramebufferLayout {
  int bits_per_pixel = 1;  // 1, 2, 4 or 8
  BitOrder bit_order = BitOrder::kMsbFirst;
  MemoryOrder order = MemoryOrder::kRowMajor;
  int pitch_bytes = 0;  // 0: the packed row length; otherwise >= it (the device chooses)

  bool operator==(const FramebufferLayout&) const = default;
};

struct DisplaySpec {
  std::string name;
  std::string description;
  int width = 0;
  int height = 0;
  LevelTable levels;
  StorageMode storage = StorageMode::kLevelNumber;
  FramebufferLayout layout;
  double peak_luminance = 100.0;  // cd/m² of level L-1
  std::string theme = "white";    // emulated screen colour (sim/screen)

  int level_count() const { return levels.levels(); }
};

// Checks every field and throws Error(kInvalidInput) naming the field and the fix.
void validate(const DisplaySpec& spec);

}  // namespace phosphor
