#include "driver/presets.h"

#include "driver/error.h"

namespace phosphor {

namespace {

DisplaySpec make(const char* name, const char* description, int w, int h, LevelTable levels,
                 StorageMode storage, FramebufferLayout layout, const char* theme) {
  DisplaySpec d;
  d.name = name;
  d.description = description;
  d.width = w;
  d.height = h;
  d.levels = std::move(levels);
  d.storage = storage;
  d.layout = layout;
  d.theme = theme;
  return d;
}

// A colour panel fed sRGB-coded level numbers, one field per component in a
// little-endian pixel of `bpp` bits: {bits, shift} of r, g, b.
DisplaySpec make_colour(const char* name, const char* description, int w, int h, int bpp,
                        const int (&fields)[3][2]) {
  static const char* const kNames[3] = {"r", "g", "b"};
  DisplaySpec d = make(name, description, w, h, LevelTable{}, StorageMode::kLevelNumber,
                       {bpp, BitOrder::kLsbFirst, MemoryOrder::kRowMajor, 0}, "colour");
  for (int c = 0; c < 3; ++c) {
    d.components.push_back({kNames[c], LevelTable::srgb(1 << fields[c][0]), fields[c][0], fields[c][1]});
  }
  d.levels = finest_component_levels(d.components);
  d.peak_luminance = 300.0;
  return d;
}

std::vector<DisplaySpec> make_presets() {
  std::vector<DisplaySpec> presets;

  presets.push_back(make("bilevel-640x480",
                         "bilevel monitor, on/off pixels, white phosphor (the default)", 640, 480,
                         LevelTable::linear(2), StorageMode::kLevelNumber,
                         {1, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0}, "white"));

  // SSD1306 OLED: GDDRAM of 8 pages x 128 columns, byte = x + (y/8)*128, bit y&7 (LSB top).
  {
    DisplaySpec d = make("ssd1306-128x64",
                         "SSD1306 OLED panel, bilevel, vertical 8-row pages, LSB = top row", 128,
                         64, LevelTable::linear(2), StorageMode::kLevelNumber,
                         {1, BitOrder::kLsbFirst, MemoryOrder::kVerticalPages, 0}, "white");
    d.peak_luminance = 150.0;
    presets.push_back(d);
  }

  // Sharp LS027B7DH01 memory LCD: line-addressed writes, LSB first, 1 = white.
  {
    DisplaySpec d = make("sharp-400x240",
                         "Sharp memory LCD (LS027B7DH01), bilevel reflective, line-addressed rows, "
                         "LSB first, 1 = white",
                         400, 240, LevelTable::linear(2), StorageMode::kLevelNumber,
                         {1, BitOrder::kLsbFirst, MemoryOrder::kLineAddressed, 0}, "lcd");
    presets.push_back(d);
  }

  // Four-grey e-paper: controller RAM holds the previous and the current image; a
  // refresh drives each pixel from one to the other, leaving a little ghost.
  {
    DisplaySpec d = make("epd4-800x480",
                         "four-level e-paper, 2 bpp, two RAM planes (previous, current)", 800, 480,
                         LevelTable::linear(4), StorageMode::kLevelNumber,
                         {2, BitOrder::kMsbFirst, MemoryOrder::kTwoPlane, 0}, "epaper");
    d.physics.ghosting = 0.02;  // after a full refresh (PocketMage's e-ink model uses 0.02)
    d.physics.refresh_hz = 1.0 / 0.45;
    presets.push_back(d);
  }

  // 32-level CRT: log spacing I_0 = 0.02 (r = 1.1345), stored as 8-bit grid-voltage codes.
  {
    DisplaySpec d = make("crt32-640x480",
                         "32-level CRT, logarithmic levels I_0 = 0.02, 8-bit grid-voltage DAC, "
                         "gamma 2.5, cut-off 0.05, green P1 phosphor",
                         640, 480, LevelTable::logarithmic(32, 0.02), StorageMode::kGridVoltage,
                         {8, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0}, "green");
    d.grid = GridVoltage{2.5, 0.05, 8, 0.0};
    d.physics.spot_sigma = 0.45;
    d.physics.persistence_ms = 20.0;
    presets.push_back(d);
  }

  // 256-level CRT: log spacing I_0 = 0.01 (r = 1.01822). Adjacent dark levels differ by
  // about a thousandth of full-scale voltage, so an 8-bit DAC would merge them: 12 bits.
  {
    DisplaySpec d = make("crt256-1024x768",
                         "256-level CRT, logarithmic levels I_0 = 0.01, gamma 2.5, 12-bit "
                         "grid-voltage DAC in 16-bit little-endian words, white P4 phosphor",
                         1024, 768, LevelTable::logarithmic(256, 0.01), StorageMode::kGridVoltage,
                         {16, BitOrder::kLsbFirst, MemoryOrder::kRowMajor, 0}, "white");
    d.grid = GridVoltage{2.5, 0.0, 12, 0.0};
    d.physics.spot_sigma = 0.5;
    d.physics.persistence_ms = 5.0;
    presets.push_back(d);
  }

  // Colour TFT: RGB565 (r 15..11, g 10..5, b 4..0), 16-bit little-endian words, the wire
  // format of ILI9341/ST7789 SPI panels and of GUD's RGB565.
  presets.push_back(make_colour("rgb565-320x240",
                                "colour TFT panel, RGB565: 32/64/32 sRGB-coded levels, 16-bit "
                                "little-endian pixels (ILI9341-style)",
                                320, 240, 16, {{5, 11}, {6, 5}, {5, 0}}));
  // Colour panel with 256 sRGB-coded levels a component, XRGB8888 little-endian (b, g, r, x).
  presets.push_back(make_colour("xrgb8888-800x480",
                                "colour panel, XRGB8888: 256 sRGB-coded levels per colour, 32-bit "
                                "little-endian pixels (bytes b, g, r, unused)",
                                800, 480, 32, {{8, 16}, {8, 8}, {8, 0}}));

  for (const auto& p : presets) validate(p);
  return presets;
}
}  // namespace

const std::vector<DisplaySpec>& display_presets() {
  static const std::vector<DisplaySpec> presets = make_presets();
  return presets;
}

const DisplaySpec& find_display_preset(const std::string& name) {
  for (const auto& p : display_presets()) {
    if (p.name == name) return p;
  }
  std::string known;
  for (const auto& p : display_presets()) known += (known.empty() ? "" : ", ") + p.name;
  throw Error(ErrorCode::kNotFound, "unknown display '" + name + "'; known displays: " + known +
                                        " (see 'phosphor list displays')");
}

}  // namespace phosphor
