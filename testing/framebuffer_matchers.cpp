#include "testing/framebuffer_matchers.h"

#include <cstdio>
#include <filesystem>

#include "driver/encode.h"
#include "driver/error.h"
#include "io/image_io.h"

namespace phosphor::testing {

namespace {

std::string current_test_stem() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string stem = info ? std::string(info->test_suite_name()) + "." + info->name() : "frame";
  for (char& c : stem) {
    if (c == '/' || c == ' ') c = '_';
  }
  return stem;
}

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

}  // namespace

FrameMatcher::FrameMatcher(DisplaySpec spec, std::string golden_path, LevelFrame expected,
                           Tolerance tolerance, std::string what)
    : spec_(std::move(spec)),
      golden_path_(std::move(golden_path)),
      expected_(std::move(expected)),
      tolerance_(tolerance),
      what_(std::move(what)) {}

bool FrameMatcher::MatchAndExplain(const std::vector<uint8_t>& framebuffer,
                                   ::testing::MatchResultListener* listener) const {
  LevelFrame actual;
  try {
    actual = decode(spec_, framebuffer);
  } catch (const Error& e) {
    *listener << "the framebuffer does not decode on display '" << spec_.name << "': " << e.what();
    return false;
  }
  return MatchAndExplain(actual, listener);
}

bool FrameMatcher::MatchAndExplain(const LevelFrame& actual, ::testing::MatchResultListener* listener) const {
  LevelFrame expected = expected_;
  std::string stem = current_test_stem();
  if (!golden_path_.empty()) {
    stem = std::filesystem::path(golden_path_).stem().string();
    std::error_code ec;
    const bool exists = std::filesystem::exists(golden_path_, ec);
    if (update_goldens_requested()) {
      const auto parent = std::filesystem::path(golden_path_).parent_path();
      if (!parent.empty()) std::filesystem::create_directories(parent, ec);
      try {
        write_pgm(golden_path_, actual, spec_.level_count() - 1);
      } catch (const Error& e) {
        *listener << "PHOSPHOR_UPDATE_GOLDEN is set but the golden could not be written: " << e.what();
        return false;
      }
      *listener << (exists ? "rewrote" : "created") << " golden " << golden_path_
                << " (PHOSPHOR_UPDATE_GOLDEN is set)";
      return true;
    }
    if (!exists) {
      *listener << "golden file " << golden_path_
                << " does not exist; run the test with PHOSPHOR_UPDATE_GOLDEN=1 to create it from this "
                   "frame, then review and commit it";
      write_difference_images(spec_, actual, actual, stem);
      return false;
    }
    try {
      const RawImage g = read_pnm(golden_path_);
      if (g.samples.channels() != 1 || g.maxval != spec_.level_count() - 1) {
        *listener << "golden " << golden_path_ << " has " << g.samples.channels() << " channel(s) and maxval "
                  << g.maxval << "; a golden for display '" << spec_.name << "' is a grey PGM with maxval "
                  << spec_.level_count() - 1;
        return false;
      }
      expected = LevelFrame(g.samples.width(), g.samples.height(), 1);
      for (size_t i = 0; i < g.samples.samples().size(); ++i) {
        expected.samples()[i] = static_cast<uint8_t>(g.samples.samples()[i]);
      }
    } catch (const Error& e) {
      *listener << "cannot read golden: " << e.what();
      return false;
    }
  }
  const Comparison c = compare_levels(expected, actual, tolerance_);
  if (c.passed && c.size_matches) {
    if (c.differing) *listener << describe_comparison(spec_, c, tolerance_, expected, actual);
    return true;
  }
  *listener << describe_comparison(spec_, c, tolerance_, expected, actual);
  const std::string dir = write_difference_images(spec_, expected, actual, stem);
  *listener << "\n  wrote " << dir << "/" << stem << ".{expected,actual,diff}.png";
  return false;
}

void FrameMatcher::DescribeTo(std::ostream* os) const {
  *os << "matches " << what_ << " on display '" << spec_.name << "'";
  if (tolerance_.max_level_diff || tolerance_.max_fraction) {
    *os << " within " << tolerance_.max_level_diff << " level(s) except for " << 100.0 * tolerance_.max_fraction
        << " % of pixels";
  }
}

void FrameMatcher::DescribeNegationTo(std::ostream* os) const {
  *os << "does not match " << what_ << " on display '" << spec_.name << "'";
}

::testing::PolymorphicMatcher<FrameMatcher> MatchesGolden(const DisplaySpec& spec, const std::string& golden_path,
                                                          Tolerance tolerance) {
  return ::testing::MakePolymorphicMatcher(
      FrameMatcher(spec, golden_path, LevelFrame(), tolerance, "golden " + golden_path));
}

::testing::PolymorphicMatcher<FrameMatcher> MatchesFrame(const DisplaySpec& spec, const LevelFrame& expected,
                                                         Tolerance tolerance) {
  return ::testing::MakePolymorphicMatcher(FrameMatcher(spec, "", expected, tolerance, "the expected frame"));
}

::testing::PolymorphicMatcher<FrameMatcher> MatchesPattern(const DisplaySpec& spec, const std::string& art) {
  return ::testing::MakePolymorphicMatcher(
      FrameMatcher(spec, "", parse_ascii_art(spec, art), Tolerance{}, "the ASCII pattern"));
}

bool CrcMatcher::MatchAndExplain(const std::vector<uint8_t>& framebuffer,
                                 ::testing::MatchResultListener* listener) const {
  const uint32_t actual = crc32(framebuffer);
  *listener << "CRC-32 of " << framebuffer.size() << " bytes is " << hex32(actual);
  return actual == crc_;
}

void CrcMatcher::DescribeTo(std::ostream* os) const { *os << "has CRC-32 " << hex32(crc_); }
void CrcMatcher::DescribeNegationTo(std::ostream* os) const { *os << "does not have CRC-32 " << hex32(crc_); }

::testing::PolymorphicMatcher<CrcMatcher> HasCrc32(uint32_t crc) {
  return ::testing::MakePolymorphicMatcher(CrcMatcher(crc));
}

}  // namespace phosphor::testing
