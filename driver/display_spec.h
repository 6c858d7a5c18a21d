// DisplaySpec: everything the host, the driver and the simulator must agree on about a
// limited-intensity display: its size, its levels, how a level is stored, and how the
// stored values lie in framebuffer memory.
#pragma once

#include <string>
#include <vector>

#include "driver/level_table.h"
#include "driver/storage.h"

namespace phosphor {

// The three ways the seed says intensity may be stored in the framebuffer.
enum class StorageMode {
  kIntensity,    // the intensity value I_k itself (fixed point or float, see IntensityStorage)
  kLevelNumber,  // the level number k (an index into a lookup table, like a pseudocolour map)
  kGridVoltage,  // a DAC code proportional to the control-grid voltage (see GridVoltage)
};

std::string to_string(StorageMode mode);

// For 1/2/4-bit pixels: which end of a byte holds the first pixel. For 16/32-bit pixels:
// the byte order of each value (kMsbFirst = big-endian, kLsbFirst = little-endian). For
// SSD1306 pages: kLsbFirst puts the top row of a page in bit 0 (the SSD1306 way).
enum class BitOrder { kMsbFirst, kLsbFirst };

enum class MemoryOrder {
  kRowMajor,       // rows of packed pixels, each row `pitch_bytes` long
  kVerticalPages,  // SSD1306 GDDRAM: 8-row pages, one byte per column, bit = row in page
  kLineAddressed,  // Sharp memory LCD: per line [line address 1..H][row data][dummy byte]
  kTwoPlane,       // e-paper controller RAM: plane 0 = previous image, plane 1 = current
};

std::string to_string(BitOrder order);
std::string to_string(MemoryOrder order);

struct FramebufferLayout {
  int bits_per_pixel = 1;  // 1, 2, 4 or 8 packed; 16 or 32 for wide stored values (row-major)
  BitOrder bit_order = BitOrder::kMsbFirst;
  MemoryOrder order = MemoryOrder::kRowMajor;
  // 0: the packed length; otherwise >= it (the device chooses). Row-major and two-plane:
  // bytes from one row to the next; vertical pages: bytes from one page to the next;
  // line-addressed: row data bytes in each line record.
  int pitch_bytes = 0;

  bool operator==(const FramebufferLayout&) const = default;
};

// The optional physical model of the emulated screen (sim/): off when zero.
struct DisplayPhysics {
  double spot_sigma = 0.0;      // Gaussian beam spot σ in pixel pitches (CRT); 0: square pixels
  double persistence_ms = 0.0;  // phosphor decay constant τ; 0: no afterglow
  double refresh_hz = 60.0;     // frames per second: Δt = 1/refresh_hz between frames
  double ghosting = 0.0;        // e-paper: share of the previous image left after a refresh

  bool operator==(const DisplayPhysics&) const = default;
};

// One colour of a colour display ("one component per colour", as the seed says): its own
// levels, and the bit field of the pixel value that holds its level number k. The pixel's
// stored value is the sum over components of k_c << shift; the layout then places that
// value like any other (row-major, bits_per_pixel wide, bit_order as byte order).
struct ColourComponent {
  std::string name;   // "r", "g", "b"
  LevelTable levels;  // I_k of this colour relative to its own peak, linear light
  int bits = 0;       // width of the field; 2^bits >= levels.levels()
  int shift = 0;      // position of the field's lowest bit in the pixel value

  bool operator==(const ColourComponent&) const = default;
};

// Linear-light weights of r, g, b in the luminance of a colour display whose primaries
// are sRGB's (ITU-R BT.709): Y = 0.2126 R + 0.7152 G + 0.0722 B.
inline constexpr double kRec709Luminance[3] = {0.2126, 0.7152, 0.0722};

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
  IntensityStorage intensity;     // used when storage == kIntensity
  GridVoltage grid;               // used when storage == kGridVoltage
  DisplayPhysics physics;
  // Empty: a monochrome display, its levels in `levels`. Otherwise a colour display with
  // the components r, g, b in this order; `levels` then repeats the component with the
  // most levels, for code that asks only how many levels there are at most.
  std::vector<ColourComponent> components;

  int level_count() const { return levels.levels(); }
  bool is_colour() const { return !components.empty(); }
  // Level-frame channels: 1, or one per component.
  int channels() const { return is_colour() ? static_cast<int>(components.size()) : 1; }
  // The levels of channel c (the display's own for a monochrome display).
  const LevelTable& channel_levels(int c) const { return is_colour() ? components[c].levels : levels; }
};

// The table a colour display's `levels` repeats: the component with the most levels
// (the first of equals).
const LevelTable& finest_component_levels(const std::vector<ColourComponent>& components);

// The screen themes a display may name (sim/screen.cpp holds their colours), and the
// same names as one comma-separated list for messages.
const std::vector<std::string>& screen_theme_names();
std::string screen_theme_list();
bool is_screen_theme(const std::string& name);

// Checks every field and throws Error(kInvalidInput) naming the field and the fix.
void validate(const DisplaySpec& spec);

// One line per aspect (levels, storage, layout, screen) with every parameter, for
// `phosphor list displays` and the report.
std::vector<std::string> describe_parameters(const DisplaySpec& spec);

}  // namespace phosphor
