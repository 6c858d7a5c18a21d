#include "sim/screen.h"

#include <array>

#include "driver/display_spec.h"
#include "driver/error.h"
#include "io/srgb.h"
#include "sim/spot_profile.h"

namespace phosphor::sim {

namespace {
// Linear-light RGB of each theme's fully lit pixel, and of its unlit background.
struct Theme {
  const char* name;
  std::array<double, 3> lit;
  std::array<double, 3> dark;
};
// Emissive themes are black where unlit; reflective ones (LCD, e-paper) show their
// darkest state as ink and their brightest as the panel's white under room light.
constexpr std::array<Theme, 6> kThemes{{
    {"white", {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},
    {"green", {0.12, 1.0, 0.18}, {0.0, 0.004, 0.0}},   // P1 phosphor
    {"amber", {1.0, 0.55, 0.05}, {0.004, 0.002, 0.0}},  // P3 phosphor
    {"lcd", {0.60, 0.62, 0.58}, {0.030, 0.032, 0.036}},     // reflective memory LCD
    {"epaper", {0.70, 0.69, 0.64}, {0.022, 0.022, 0.026}},  // electrophoretic ink on paper
    {"colour", {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}},  // a colour display: each primary its own light
}};

const Theme& find_theme(const std::string& name) {
  for (const Theme& t : kThemes) {
    if (name == t.name) return t;
  }
  throw Error(ErrorCode::kInvalidInput,
              "unknown screen theme '" + name + "'; known themes: " + screen_theme_list());
}

// The theme's colour at relative light l (one value, or r, g, b of a colour display),
// mixed in linear light, encoded as sRGB.
inline void shade(const Theme& t, const float* l, int channels, uint8_t* rgb) {
  for (int c = 0; c < 3; ++c) {
    const double v = l[channels == 3 ? c : 0];
    rgb[c] = linear_to_srgb8(t.dark[c] + v * (t.lit[c] - t.dark[c]));
  }
}

// Each channel's light through the spot profile (the spots of r, g and b add alike).
Frame<float> spread_channels(const Frame<float>& light, int scale, double sigma) {
  if (light.channels() == 1) return spread_spots(light, scale, sigma);
  Frame<float> out;
  for (int c = 0; c < light.channels(); ++c) {
    Frame<float> plane(light.width(), light.height(), 1);
    for (size_t i = 0; i < plane.samples().size(); ++i) plane.samples()[i] = light.samples()[i * light.channels() + c];
    const Frame<float> spread = spread_spots(plane, scale, sigma);
    if (c == 0) out = Frame<float>(spread.width(), spread.height(), light.channels());
    for (size_t i = 0; i < spread.samples().size(); ++i) out.samples()[i * light.channels() + c] = spread.samples()[i];
  }
  return out;
}
}  // namespace

void check_theme(const std::string& theme) { find_theme(theme); }

Frame<uint8_t> render_screen(const Frame<float>& lum, const ScreenOptions& o) {
  const Theme& theme = find_theme(o.theme);
  if (o.scale < 1 || o.scale > 64 || o.gap < 0 || o.gap >= o.scale) {
    throw Error(ErrorCode::kInvalidInput, "screen scale must be in 1..64 and gap in 0..scale-1");
  }
  const int channels = lum.channels();
  if (channels != 1 && channels != 3) {
    throw Error(ErrorCode::kInvalidInput, "screen light has " + std::to_string(channels) +
                                              " channels; give 1 (luminance) or 3 (r, g, b)");
  }
  if (o.spot_sigma > 0.0) {
    const Frame<float> light = spread_channels(lum, o.scale, o.spot_sigma);
    Frame<uint8_t> out(light.width(), light.height(), 3);
    for (int y = 0; y < light.height(); ++y) {
      for (int x = 0; x < light.width(); ++x) shade(theme, &light.at(x, y), channels, &out.at(x, y, 0));
    }
    return out;
  }
  Frame<uint8_t> out(lum.width() * o.scale, lum.height() * o.scale, 3);
  std::array<uint8_t, 3> gap_rgb;
  const float dark = 0.0f;
  shade(theme, &dark, 1, gap_rgb.data());
  for (int y = 0; y < lum.height(); ++y) {
    for (int x = 0; x < lum.width(); ++x) {
      std::array<uint8_t, 3> rgb;
      shade(theme, &lum.at(x, y), channels, rgb.data());
      for (int sy = 0; sy < o.scale; ++sy) {
        for (int sx = 0; sx < o.scale; ++sx) {
          const bool in_gap = sx >= o.scale - o.gap || sy >= o.scale - o.gap;
          for (int c = 0; c < 3; ++c) {
            out.at(x * o.scale + sx, y * o.scale + sy, c) = in_gap ? gap_rgb[c] : rgb[c];
          }
        }
      }
    }
  }
  return out;
}

}  // namespace phosphor::sim
