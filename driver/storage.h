// Storage modes: the value a framebuffer holds for level k, and the exact way back.
//
// The seed names three: the intensity I_k itself, the level number k (an index into a
// lookup table), and a value proportional to the control-grid voltage. Each is a real
// encoding here; every level gets a distinct code, so k -> stored -> k is exact, and
// validate() refuses a spec whose codes would collide, naming the parameter to raise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phosphor {

struct DisplaySpec;

enum class IntensityFormat {
  kFixedPoint,  // code = round(I_k · (2^bits − 1)), an unsigned fixed-point fraction
  kFloat32,     // the IEEE-754 binary32 bit pattern of I_k (needs 32 bits per pixel)
};

std::string to_string(IntensityFormat format);

struct IntensityStorage {
  IntensityFormat format = IntensityFormat::kFixedPoint;
  int bits = 8;  // fixed point: fraction bits, 1..32 and <= bits_per_pixel

  bool operator==(const IntensityStorage&) const = default;
};

// The CRT transfer I = a·(V − V_0)^γ for V >= V_0 (and 0 below), V normalised to the
// DAC's full scale. A level is stored as the DAC code nearest to
// V_k = V_0 + (I_k / a)^(1/γ).
struct GridVoltage {
  double gamma = 2.5;   // γ, 1..3.5 (CRTs measure between 2 and 3)
  double cutoff = 0.0;  // V_0, the cut-off voltage as a fraction of full scale, 0 <= V_0 < 1
  int dac_bits = 8;     // 1..16 and <= bits_per_pixel
  double gain = 0.0;    // a; 0 means "full scale gives I = 1": a = (1 − V_0)^(−γ)

  bool operator==(const GridVoltage&) const = default;
};

// The gain a in use (resolves the 0 = automatic case).
double grid_gain(const GridVoltage& grid);
// Normalised grid voltage V for relative intensity I (0..1) under the transfer.
double grid_voltage_for(const GridVoltage& grid, double intensity);
// Relative intensity for normalised grid voltage V (clipped to 0 below cut-off).
double intensity_for_voltage(const GridVoltage& grid, double voltage);

// Bits one stored value needs under the spec's storage mode.
int stored_bits(const DisplaySpec& spec);
// The stored code of one level, computed directly (validate() has checked the codes are
// distinct); cheap enough to call per pixel.
uint32_t stored_code(const DisplaySpec& spec, int level);
// The stored code of every level, index k; strictly increasing. Throws
// Error(kInvalidInput) when two levels would share a code, naming the fix.
std::vector<uint32_t> stored_values(const DisplaySpec& spec);
// The light a stored code makes (relative to peak) under the storage mode's own transfer,
// for any code, not only level codes: a LUT index past the table throws kInvalidInput.
double intensity_of_stored(const DisplaySpec& spec, uint32_t value);
// The light each level of channel `channel` shows, relative to its peak, index k: level
// k's stored code read back through the storage mode's transfer, so a grid-voltage level
// shows a·(V − V_0)^γ at its DAC-rounded voltage and a fixed-point level its rounded
// fraction, which can differ from I_k; a colour component's lookup-table entry I_k. What
// the simulated display emits and what every error figure scores.
std::vector<float> shown_level_light(const DisplaySpec& spec, int channel = 0);
// The level whose code is nearest in intensity to `value` (for devices fed arbitrary codes).
int nearest_level_of_stored(const DisplaySpec& spec, uint32_t value);

// A stored code as a person reads it: "k=3", "I=0x80 (0.50196)", "V=0.435 (code 111)".
std::string describe_stored(const DisplaySpec& spec, uint32_t value);

}  // namespace phosphor
