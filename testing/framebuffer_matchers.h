// GoogleTest matchers for a simulated display's framebuffer (phosphor::testing).
//
//   EXPECT_THAT(model.framebuffer(), MatchesGolden(spec, "golden/ramp.pgm"));
//   EXPECT_THAT(levels, MatchesGolden(spec, "golden/ramp.pgm", Tolerance{1, 0.001}));
//   EXPECT_THAT(levels, MatchesPattern(spec, R"(
//       .##.
//       #..#)"));
//   EXPECT_THAT(model.framebuffer(), HasCrc32(0x1c291ca3));
//
// The actual value is the device's framebuffer bytes (std::vector<uint8_t>, decoded with
// the spec's storage mode and layout) or a LevelFrame. Golden files are levels.pgm files:
// binary PGM, one level number k per pixel, maxval L − 1. A missing golden is a failure
// unless PHOSPHOR_UPDATE_GOLDEN=1, which writes (or rewrites) it from the actual frame.
// On a mismatch the matcher explains in the display's native units and writes
// expected/actual/diff PNGs to $PHOSPHOR_TEST_OUTPUT_DIR (default ./phosphor-test-output).
#pragma once

#include <gmock/gmock.h>

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/level_frame.h"
#include "testing/framebuffer_compare.h"

namespace phosphor::testing {

class FrameMatcher {
 public:
  // Golden file (golden_path non-empty) or an in-memory expected frame.
  FrameMatcher(DisplaySpec spec, std::string golden_path, LevelFrame expected, Tolerance tolerance,
               std::string what);

  bool MatchAndExplain(const std::vector<uint8_t>& framebuffer, ::testing::MatchResultListener* listener) const;
  bool MatchAndExplain(const LevelFrame& actual, ::testing::MatchResultListener* listener) const;
  void DescribeTo(std::ostream* os) const;
  void DescribeNegationTo(std::ostream* os) const;

 private:
  DisplaySpec spec_;
  std::string golden_path_;
  LevelFrame expected_;
  Tolerance tolerance_;
  std::string what_;
};

// The frame equals (within `tolerance`) the levels stored in a golden PGM file.
::testing::PolymorphicMatcher<FrameMatcher> MatchesGolden(const DisplaySpec& spec, const std::string& golden_path,
                                                          Tolerance tolerance = {});
// The frame equals (within `tolerance`) an expected level frame.
::testing::PolymorphicMatcher<FrameMatcher> MatchesFrame(const DisplaySpec& spec, const LevelFrame& expected,
                                                         Tolerance tolerance = {});
// The frame equals an ASCII-art picture ('.' = 0, '#' = top level, 1-9 a-z between).
::testing::PolymorphicMatcher<FrameMatcher> MatchesPattern(const DisplaySpec& spec, const std::string& art);

class CrcMatcher {
 public:
  explicit CrcMatcher(uint32_t crc) : crc_(crc) {}
  bool MatchAndExplain(const std::vector<uint8_t>& framebuffer, ::testing::MatchResultListener* listener) const;
  void DescribeTo(std::ostream* os) const;
  void DescribeNegationTo(std::ostream* os) const;

 private:
  uint32_t crc_;
};

// The framebuffer's CRC-32 (as vkms computes over its output) equals `crc`.
::testing::PolymorphicMatcher<CrcMatcher> HasCrc32(uint32_t crc);

}  // namespace phosphor::testing
