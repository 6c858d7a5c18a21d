// Comparing a simulated display's framebuffer with what a test expects, in the display's
// own units: level k, intensity I_k, the stored code (LUT index, fixed-point, float32 or
// grid-voltage DAC code) and the byte and bit it lives in. The GoogleTest matchers in
// testing/framebuffer_matchers.h are thin wrappers around these functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/level_frame.h"

namespace phosphor::testing {

// How far actual may stray from expected. A pixel is out of tolerance when its level
// differs by more than max_level_diff; the match passes while at most max_fraction of
// all pixels are out of tolerance. The default is an exact match.
struct Tolerance {
  int max_level_diff = 0;
  double max_fraction = 0.0;
};

struct PixelDifference {
  int x = 0, y = 0;
  int expected_level = 0, actual_level = 0;
};

struct Comparison {
  bool size_matches = true;
  size_t pixels = 0;
  size_t differing = 0;          // level differs at all
  size_t out_of_tolerance = 0;   // level differs by more than max_level_diff
  int max_level_diff = 0;
  double mean_abs_level_diff = 0.0;
  Rect bounding_box;             // of the differing pixels
  std::optional<PixelDifference> first;  // in raster order
  bool passed = false;
};

Comparison compare_levels(const LevelFrame& expected, const LevelFrame& actual, const Tolerance& tolerance);

// The failure report: counts and share, bounding box, max/mean difference, the first
// differing pixel in native units, and, when `framebuffer` holds the actual bytes, the
// byte and bit of that pixel in the display's layout.
std::string describe_comparison(const DisplaySpec& spec, const Comparison& c, const Tolerance& tolerance,
                                const LevelFrame& expected, const LevelFrame& actual);

// Small displays only (width <= 160, height <= 100): the frame as ASCII art, one
// character per pixel ('.' level 0, '#' the top level, 1-9 a-z for levels between).
std::string ascii_art(const DisplaySpec& spec, const LevelFrame& frame);
// Parses ASCII art in the same alphabet. Leading and trailing blank lines and the common
// indentation are ignored, so raw string literals can be indented with the code.
// Throws Error(kInvalidInput) naming the row and column of a bad character.
LevelFrame parse_ascii_art(const DisplaySpec& spec, const std::string& art);

// Writes <dir>/<stem>.expected.png, .actual.png and .diff.png (the actual picture dimmed,
// differing pixels red) and returns the folder. dir: $PHOSPHOR_TEST_OUTPUT_DIR, else
// ./phosphor-test-output.
std::string write_difference_images(const DisplaySpec& spec, const LevelFrame& expected,
                                    const LevelFrame& actual, const std::string& stem);

// CRC-32 (IEEE 802.3, the zlib/vkms polynomial) of framebuffer bytes.
uint32_t crc32(const std::vector<uint8_t>& bytes);

// True when PHOSPHOR_UPDATE_GOLDEN is set to a non-empty value other than "0".
bool update_goldens_requested();

}  // namespace phosphor::testing
