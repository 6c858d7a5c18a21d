// The matchers catch a planted one-pixel difference and say exactly where it is.
#include "testing/framebuffer_matchers.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "driver/encode.h"
#include "driver/presets.h"
#include "io/image_io.h"

namespace phosphor::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

class Matchers : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phosphor_matchers_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ::setenv("PHOSPHOR_TEST_OUTPUT_DIR", (dir_ / "out").c_str(), 1);
    ::unsetenv("PHOSPHOR_UPDATE_GOLDEN");
  }
  void TearDown() override {
    ::unsetenv("PHOSPHOR_TEST_OUTPUT_DIR");
    ::unsetenv("PHOSPHOR_UPDATE_GOLDEN");
    fs::remove_all(dir_);
  }
  template <typename M, typename T>
  static std::pair<bool, std::string> explain(const M& matcher, const T& value) {
    ::testing::StringMatchResultListener listener;
    const bool ok = ::testing::ExplainMatchResult(matcher, value, &listener);
    return {ok, listener.str()};
  }
  fs::path dir_;
};

LevelFrame checker(const DisplaySpec& d) {
  LevelFrame f(d.width, d.height, 1);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) f.at(x, y) = static_cast<uint8_t>(((x / 4 + y / 4) % 2) * (d.level_count() - 1));
  return f;
}

TEST_F(Matchers, APlantedOnePixelDifferenceOnAnSsd1306IsReportedPrecisely) {
  const DisplaySpec& d = find_display_preset("ssd1306-128x64");
  const LevelFrame frame = checker(d);
  const std::string golden = (dir_ / "checker.pgm").string();
  write_pgm(golden, frame, 1);
  std::vector<uint8_t> fb = encode(d, frame);
  EXPECT_THAT(fb, MatchesGolden(d, golden));

  // Pixel (17, 9) is page 1, column 17: byte 17 + 128 = 145, bit 9 & 7 = 1. It is dark in
  // the checker (17/4 + 9/4 = 6 is even); plant the fault by switching it on.
  ASSERT_EQ(frame.at(17, 9), 0);
  fb[145] ^= 0x02;
  const auto [ok, why] = explain(MatchesGolden(d, golden), fb);
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("1 of 8192 pixels differ (0.01221 %)"));
  EXPECT_THAT(why, HasSubstr("bounding box: x 17..17, y 9..9 (1x1)"));
  EXPECT_THAT(why, HasSubstr("first difference at (17, 9)"));
  EXPECT_THAT(why, HasSubstr("expected k=0, I_k=0, stored LUT index 0"));
  EXPECT_THAT(why, HasSubstr("actual   k=1, I_k=1, stored LUT index 1"));
  EXPECT_THAT(why, HasSubstr("vertical-pages memory: byte 145 (0x91), bit 1 (mask 0x02): expected 0, actual 1"));
  EXPECT_THAT(why, HasSubstr("checker.{expected,actual,diff}.png"));

  const RawImage diff = read_png((dir_ / "out" / "checker.diff.png").string());
  int red = 0;
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x)
      if (diff.samples.at(x, y, 0) == 255 && diff.samples.at(x, y, 1) == 0) {
        ++red;
        EXPECT_EQ(x, 17);
        EXPECT_EQ(y, 9);
      }
  EXPECT_EQ(red, 1);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "checker.expected.png"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "checker.actual.png"));
}

TEST_F(Matchers, GridVoltageDifferencesAreReportedAsDacCodesAndBytes) {
  DisplaySpec d = find_display_preset("crt256-1024x768");
  d.width = 32;
  d.height = 16;
  LevelFrame expected(32, 16, 1, 0);
  for (int x = 0; x < 32; ++x) expected.at(x, 3) = static_cast<uint8_t>(x * 8);
  LevelFrame actual = expected;
  actual.at(5, 3) = 41;  // 40 expected
  const auto [ok, why] = explain(MatchesFrame(d, expected), actual);
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("1 of 512 pixels differ"));
  EXPECT_THAT(why, HasSubstr("expected k=40"));
  EXPECT_THAT(why, HasSubstr("actual   k=41"));
  EXPECT_THAT(why, HasSubstr("DAC code " + std::to_string(stored_value(d, 40)) + " of 4095"));
  EXPECT_THAT(why, HasSubstr("bytes 202..203 (0xca), little-endian"));  // (3·32 + 5)·2
}

TEST_F(Matchers, ToleranceAllowsSmallOrRareDifferences) {
  DisplaySpec d = find_display_preset("crt32-640x480");
  d.width = 100;
  d.height = 10;
  LevelFrame expected(100, 10, 1, 10);
  LevelFrame actual = expected;
  actual.at(1, 1) = 11;
  actual.at(2, 2) = 9;
  actual.at(3, 3) = 13;  // off by 3
  EXPECT_THAT(actual, Not(MatchesFrame(d, expected)));
  EXPECT_THAT(actual, Not(MatchesFrame(d, expected, Tolerance{1, 0.0})));  // the 3 is too far
  EXPECT_THAT(actual, MatchesFrame(d, expected, Tolerance{1, 0.001}));     // 1 of 1000 may be
  EXPECT_THAT(actual, MatchesFrame(d, expected, Tolerance{3, 0.0}));
  EXPECT_THAT(actual, MatchesFrame(d, expected, Tolerance{0, 0.003}));
  const auto [ok, why] = explain(MatchesFrame(d, expected, Tolerance{1, 0.0}), actual);
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("3 of 1000 pixels differ (0.3 %), 1 by more than 1 level(s)"));
  EXPECT_THAT(why, HasSubstr("bounding box: x 1..3, y 1..3 (3x3)"));
  EXPECT_THAT(why, HasSubstr("level difference: max 3"));
}

TEST_F(Matchers, AsciiPatternsForSmallDisplays) {
  DisplaySpec d = find_display_preset("epd4-800x480");
  d.width = 6;
  d.height = 3;
  LevelFrame f(6, 3, 1, 0);
  f.at(1, 0) = 3;
  f.at(2, 1) = 1;
  f.at(3, 2) = 2;
  EXPECT_THAT(f, MatchesPattern(d, R"(
      .#....
      ..1...
      ...2..
  )"));
  EXPECT_THAT(encode(d, f), MatchesPattern(d, ".#....\n..1...\n...2.."));
  const auto [ok, why] = explain(MatchesPattern(d, ".#....\n..1...\n...1.."), f);
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("first difference at (3, 2)"));
  EXPECT_THAT(why, HasSubstr("two-plane memory: byte 10 (0xa), bits 0..1 (mask 0x03): expected 01, actual 10"));
  EXPECT_THAT(why, HasSubstr("...1..   ...2..   ...X.."));
  EXPECT_THROW(MatchesPattern(d, ".#....\n..5...\n......"), Error) << "5 is no level of a 4-level display";
  EXPECT_THROW(MatchesPattern(d, ".#...\n......\n......"), Error) << "short row";
}

TEST_F(Matchers, MissingGoldenFailsUnlessUpdateIsRequested) {
  const DisplaySpec& d = find_display_preset("ssd1306-128x64");
  const LevelFrame frame = checker(d);
  const std::string golden = (dir_ / "sub" / "new.pgm").string();
  auto [ok, why] = explain(MatchesGolden(d, golden), frame);
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("does not exist; run the test with PHOSPHOR_UPDATE_GOLDEN=1"));
  EXPECT_FALSE(fs::exists(golden));

  ::setenv("PHOSPHOR_UPDATE_GOLDEN", "1", 1);
  std::tie(ok, why) = explain(MatchesGolden(d, golden), frame);
  EXPECT_TRUE(ok);
  EXPECT_THAT(why, HasSubstr("created golden"));
  ::unsetenv("PHOSPHOR_UPDATE_GOLDEN");
  EXPECT_THAT(frame, MatchesGolden(d, golden));
  LevelFrame other = frame;
  other.at(0, 0) ^= 1;
  EXPECT_THAT(other, Not(MatchesGolden(d, golden)));
  ::setenv("PHOSPHOR_UPDATE_GOLDEN", "0", 1);
  EXPECT_THAT(other, Not(MatchesGolden(d, golden))) << "0 means no update";
}

TEST_F(Matchers, AGoldenForAnotherDisplayIsRejected) {
  const std::string golden = (dir_ / "four.pgm").string();
  write_pgm(golden, LevelFrame(128, 64, 1, 2), 3);
  const DisplaySpec& d = find_display_preset("ssd1306-128x64");
  const auto [ok, why] = explain(MatchesGolden(d, golden), LevelFrame(128, 64, 1));
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("maxval 3"));
  const auto [ok2, why2] = explain(MatchesFrame(d, LevelFrame(64, 64, 1)), LevelFrame(128, 64, 1));
  EXPECT_FALSE(ok2);
  EXPECT_THAT(why2, HasSubstr("expected a 64x64 frame, got 128x64"));
}

TEST_F(Matchers, BytesThatAreNoLevelAreExplained) {
  DisplaySpec d = find_display_preset("crt32-640x480");
  d.width = 4;
  d.height = 1;
  const auto [ok, why] = explain(MatchesFrame(d, LevelFrame(4, 1, 1)), std::vector<uint8_t>{1, 2, 3, 4});
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("does not decode"));
}

TEST_F(Matchers, Crc32MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32(std::vector<uint8_t>(s.begin(), s.end())), 0xCBF43926u);
  const std::vector<uint8_t> fb(16, 0);
  EXPECT_THAT(fb, HasCrc32(crc32(fb)));
  const auto [ok, why] = explain(HasCrc32(0x12345678), fb);
  EXPECT_FALSE(ok);
  EXPECT_THAT(why, HasSubstr("CRC-32 of 16 bytes is 0x"));
}

}  // namespace
}  // namespace phosphor::testing
