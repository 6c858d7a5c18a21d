#include "driver/display_spec.h"

#include <cmath>
#include <cstdio>

#include "driver/error.h"
#include "driver/layout.h"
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
    case MemoryOrder::kVerticalPages: return "vertical-pages";
    case MemoryOrder::kLineAddressed: return "line-addressed";
    case MemoryOrder::kTwoPlane: return "two-plane";
  }
  return "unknown";
}

const std::vector<std::string>& screen_theme_names() {
  static const std::vector<std::string> names{"white", "green", "amber", "lcd", "epaper", "colour"};
  return names;
}

std::string screen_theme_list() {
  std::string list;
  for (const auto& n : screen_theme_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

bool is_screen_theme(const std::string& name) {
  for (const auto& n : screen_theme_names()) {
    if (n == name) return true;
  }
  return false;
}

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& what) {
  throw Error(ErrorCode::kInvalidInput, where + ": " + what);
}
}  // namespace

const LevelTable& finest_component_levels(const std::vector<ColourComponent>& components) {
  size_t best = 0;
  for (size_t c = 1; c < components.size(); ++c) {
    if (components[c].levels.levels() > components[best].levels.levels()) best = c;
  }
  return components.at(best).levels;
}

namespace {
// A colour display: three components r, g, b with disjoint bit fields that hold their
// levels, inside one row-major pixel value of level numbers.
void validate_components(const DisplaySpec& spec, const std::string& where) {
  static const char* const kNames[3] = {"r", "g", "b"};
  if (spec.components.size() != 3) {
    bad(where, "has " + std::to_string(spec.components.size()) +
                   " colour components; a colour display has three: r, g, b");
  }
  uint64_t used = 0;
  for (size_t c = 0; c < spec.components.size(); ++c) {
    const ColourComponent& k = spec.components[c];
    const std::string here = "components[" + std::to_string(c) + "]";
    if (k.name != kNames[c]) bad(where, here + " is named '" + k.name + "'; name the components r, g, b in this order");
    if (k.levels.levels() < kMinLevels) bad(where, here + " has no level table; give 2 to 256 levels");
    if (k.bits < 1 || k.bits > 8) bad(where, here + ".bits " + std::to_string(k.bits) + " is outside 1..8");
    if ((1 << k.bits) < k.levels.levels()) {
      bad(where, here + ": " + std::to_string(k.levels.levels()) + " levels do not fit in " +
                     std::to_string(k.bits) + " bits; raise " + here + ".bits");
    }
    if (k.shift < 0 || k.shift + k.bits > spec.layout.bits_per_pixel) {
      bad(where, here + ": bits " + std::to_string(k.shift) + ".." + std::to_string(k.shift + k.bits - 1) +
                     " lie outside the " + std::to_string(spec.layout.bits_per_pixel) +
                     "-bit pixel; lower " + here + ".shift or raise bits_per_pixel");
    }
    const uint64_t field = ((uint64_t{1} << k.bits) - 1) << k.shift;
    if (used & field) bad(where, here + " overlaps the bits of an earlier component; move its shift");
    used |= field;
  }
  if (spec.storage != StorageMode::kLevelNumber) {
    bad(where, "a colour display stores each component's level number k; set storage to \"level\"");
  }
  if (spec.layout.order != MemoryOrder::kRowMajor) {
    bad(where, "a colour display needs a row-major layout, not " + to_string(spec.layout.order));
  }
  if (spec.layout.bits_per_pixel < 4) {
    bad(where, "a colour pixel of three components needs at least 4 bits per pixel");
  }
  if (!(spec.levels == finest_component_levels(spec.components))) {
    bad(where, "levels must repeat the component with the most levels (finest_component_levels)");
  }
  if (spec.theme != "colour") bad(where, "a colour display shows its own colours; set theme to \"colour\"");
}
}  // namespace

void validate(const DisplaySpec& spec) {
  const std::string where = "display '" + spec.name + "'";
  check_frame_size(spec.width, spec.height, 1, where);
  if (spec.levels.levels() < kMinLevels) bad(where, "has no level table; give 2 to 256 levels");
  const int bpp = spec.layout.bits_per_pixel;
  const MemoryOrder order = spec.layout.order;
  if (bpp != 1 && bpp != 2 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 32) {
    bad(where, "bits_per_pixel " + std::to_string(bpp) + " is not 1, 2, 4, 8, 16 or 32");
  }
  if (bpp > 8 && order != MemoryOrder::kRowMajor && order != MemoryOrder::kTwoPlane) {
    bad(where, std::to_string(bpp) + " bits per pixel need a row-major or two-plane layout, not " +
                   to_string(order));
  }
  if (order == MemoryOrder::kVerticalPages && bpp != 1) {
    bad(where, "vertical pages (SSD1306) hold 1 bit per pixel; set bits_per_pixel to 1");
  }
  if (order == MemoryOrder::kLineAddressed && spec.height > 255) {
    bad(where, "a line-addressed (Sharp memory LCD) layout addresses lines with one byte, so at "
               "most 255 lines; height is " + std::to_string(spec.height));
  }

  if (spec.is_colour()) {
    validate_components(spec, where);
  } else if (spec.theme == "colour") {
    bad(where, "theme \"colour\" is for colour displays (with components); choose one of " +
                   screen_theme_list());
  }

  switch (spec.storage) {
    case StorageMode::kLevelNumber:
      if (spec.is_colour()) break;  // each component's field was checked above
      if (bpp < 32 && spec.level_count() > (1 << bpp)) {
        bad(where, std::to_string(spec.level_count()) + " levels do not fit in " +
                       std::to_string(bpp) + " bits per pixel; raise bits_per_pixel");
      }
      break;
    case StorageMode::kIntensity:
      if (spec.intensity.format == IntensityFormat::kFloat32) {
        if (bpp != 32) bad(where, "float32 intensity storage needs bits_per_pixel 32");
      } else {
        if (spec.intensity.bits < 1 || spec.intensity.bits > 32) {
          bad(where, "intensity.bits " + std::to_string(spec.intensity.bits) + " is outside 1..32");
        }
        if (spec.intensity.bits > bpp) {
          bad(where, "intensity.bits " + std::to_string(spec.intensity.bits) +
                         " do not fit in bits_per_pixel " + std::to_string(bpp) +
                         "; raise bits_per_pixel");
        }
      }
      break;
    case StorageMode::kGridVoltage: {
      const GridVoltage& g = spec.grid;
      if (!(g.gamma >= 1.0 && g.gamma <= 3.5)) {
        bad(where, "grid.gamma " + std::to_string(g.gamma) + " is outside 1..3.5 (CRTs: 2-3)");
      }
      if (!(g.cutoff >= 0.0 && g.cutoff < 1.0)) {
        bad(where, "grid.cutoff V_0 " + std::to_string(g.cutoff) +
                       " must be in [0, 1) of the DAC's full scale");
      }
      if (g.dac_bits < 1 || g.dac_bits > 16) {
        bad(where, "grid.dac_bits " + std::to_string(g.dac_bits) + " is outside 1..16");
      }
      if (g.dac_bits > bpp) {
        bad(where, "grid.dac_bits " + std::to_string(g.dac_bits) + " do not fit in bits_per_pixel " +
                       std::to_string(bpp) + "; raise bits_per_pixel");
      }
      if (!(g.gain >= 0.0) || !std::isfinite(g.gain)) bad(where, "grid.gain must be >= 0 (0: automatic)");
      if (g.gain > 0.0 && g.gain * std::pow(1.0 - g.cutoff, g.gamma) < 1.0 - 1e-12) {
        bad(where, "grid.gain a = " + std::to_string(g.gain) +
                       " cannot reach the brightest level: a·(1 − V_0)^γ < 1; raise grid.gain or "
                       "use 0 for automatic");
      }
      break;
    }
  }

  const long packed_row = packed_row_bytes(spec);
  if (spec.layout.pitch_bytes != 0 && spec.layout.pitch_bytes < packed_row) {
    bad(where, "pitch " + std::to_string(spec.layout.pitch_bytes) +
                   " bytes is shorter than a packed row (" + std::to_string(packed_row) +
                   " bytes); use 0 for packed rows or a pitch >= " + std::to_string(packed_row));
  }
  if (spec.layout.pitch_bytes > kMaxPitchBytes) {
    bad(where, "pitch " + std::to_string(spec.layout.pitch_bytes) + " bytes is past the limit of " +
                   std::to_string(kMaxPitchBytes));
  }
  if (framebuffer_size(spec) > kMaxFramebufferBytes) {
    bad(where, "framebuffer of " + std::to_string(framebuffer_size(spec)) +
                   " bytes is past the limit of " + std::to_string(kMaxFramebufferBytes) +
                   "; use a smaller size or fewer bits per pixel");
  }
  if (!is_screen_theme(spec.theme)) {
    bad(where, "unknown screen theme '" + spec.theme + "'; known themes: " + screen_theme_list());
  }
  if (!(spec.peak_luminance > 0.0) || !std::isfinite(spec.peak_luminance)) {
    bad(where, "peak_luminance must be > 0 cd/m²");
  }
  const DisplayPhysics& p = spec.physics;
  if (!(p.spot_sigma >= 0.0 && p.spot_sigma <= 8.0)) {
    bad(where, "physics.spot_sigma " + std::to_string(p.spot_sigma) + " must be in 0..8 pixel pitches");
  }
  if (!(p.persistence_ms >= 0.0 && p.persistence_ms <= 1e6)) {
    bad(where, "physics.persistence_ms must be in 0..1e6");
  }
  if (!(p.refresh_hz > 0.0 && p.refresh_hz <= 1e4)) bad(where, "physics.refresh_hz must be in (0, 10000]");
  if (!(p.ghosting >= 0.0 && p.ghosting < 1.0)) bad(where, "physics.ghosting must be in [0, 1)");

  stored_values(spec);  // throws when two levels would share a code, naming the fix
}

}  // namespace phosphor

namespace phosphor {

namespace {
std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}
}  // namespace

std::vector<std::string> describe_parameters(const DisplaySpec& d) {
  std::vector<std::string> lines;
  std::string levels = "levels: " + std::to_string(d.level_count()) + " " + to_string(d.levels.spacing());
  if (d.levels.spacing() == LevelSpacing::kLogarithmic) {
    levels += format(" I_k = I_0·r^k, I_0 = %.4g, r = %.6g", d.levels[0], d.levels[1] / d.levels[0]);
  } else {
    levels += format(", I_0 = %.4g", d.levels[0]);
  }
  if (!d.is_colour()) lines.push_back(levels);  // a colour display lists each component's
  if (d.is_colour()) {
    std::string colour = "colour:";
    for (const ColourComponent& c : d.components) {
      colour += " " + c.name + " " + std::to_string(c.levels.levels()) + " " + to_string(c.levels.spacing()) +
                " levels in bits " + std::to_string(c.shift + c.bits - 1) + ".." + std::to_string(c.shift) + ";";
    }
    colour.pop_back();
    lines.push_back(colour);
  }
  std::string storage = "storage: " + to_string(d.storage);
  switch (d.storage) {
    case StorageMode::kLevelNumber: storage += " (index into the level table)"; break;
    case StorageMode::kIntensity:
      storage += " " + to_string(d.intensity.format);
      if (d.intensity.format == IntensityFormat::kFixedPoint) {
        storage += " " + std::to_string(d.intensity.bits) + " bits";
      }
      break;
    case StorageMode::kGridVoltage:
      storage += format(" I = a·(V − V_0)^γ, γ = %.3g, V_0 = %.3g, a = %.4g", d.grid.gamma,
                        d.grid.cutoff, grid_gain(d.grid)) +
                 ", " + std::to_string(d.grid.dac_bits) + "-bit DAC";
      break;
  }
  lines.push_back(storage);
  lines.push_back("layout: " + to_string(d.layout.order) + ", " +
                  std::to_string(d.layout.bits_per_pixel) + " bpp " + to_string(d.layout.bit_order) +
                  ", pitch " + std::to_string(row_pitch(d)) + " bytes, framebuffer " +
                  std::to_string(framebuffer_size(d)) + " bytes");
  std::string screen = "screen: theme " + d.theme + format(", peak %.4g cd/m²", d.peak_luminance);
  if (d.physics.spot_sigma > 0) screen += format(", spot σ = %.3g pitch", d.physics.spot_sigma);
  if (d.physics.persistence_ms > 0) screen += format(", persistence τ = %.4g ms", d.physics.persistence_ms);
  if (d.physics.ghosting > 0) screen += format(", ghosting %.3g", d.physics.ghosting);
  screen += format(", %.4g Hz", d.physics.refresh_hz);
  lines.push_back(screen);
  return lines;
}

}  // namespace phosphor
