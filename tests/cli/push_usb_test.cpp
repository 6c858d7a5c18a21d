// `phosphor push` and `phosphor list devices` as a user runs them, against a simulated GUD
// display on umockdev's emulated bus: the phosphor process uses the real libusb, and the
// display (answered from this test process) receives exactly what `--to sim:` shows.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "driver/presets.h"
#include "io/image_io.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/gud/gud_display.h"
#include "tests/cli/cli_runner.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

class PushUsb : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("phosphor-push-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // A grey ramp with a bright square: every level of a four-level display occurs.
    std::ofstream pgm(dir / "in.pgm", std::ios::binary);
    const int w = 160, h = 96;
    pgm << "P5 " << w << " " << h << " 255\n";
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) pgm.put(static_cast<char>((x > 60 && x < 90 && y > 30 && y < 60) ? 255 : x * 255 / (w - 1)));
  }
  void TearDown() override { fs::remove_all(dir); }

  std::shared_ptr<sim::gud_sim::GudUsbDevice> plug(const std::string& preset) {
    sim::gud_sim::GudDisplayConfig c;
    c.spec = find_display_preset(preset);
    auto device = std::make_shared<sim::gud_sim::GudUsbDevice>(c);
    bridge.plug(device);
    return device;
  }

  sim::bridge::UmockdevBridge bridge;
  fs::path dir;
};

// Inputs are read before any device is opened: a missing image or a bad scene is the error,
// even with a display plugged in, and the display is never connected.
TEST_F(PushUsb, BadInputIsReportedBeforeTheDeviceIsOpened) {
  plug("epd4-800x480");
  std::ofstream(dir / "bad.json") << "{\"lights\": [";
  for (const std::string& input : {(dir / "missing.png").string(), (dir / "bad.json").string()}) {
    const testing::CommandResult r =
        testing::run_phosphor("push " + (dir / "in.pgm").string() + " " + input + " --to usb");
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(input), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("push: usb:"), std::string::npos) << "connected before reading its input: " << r.output;
  }
}

TEST_F(PushUsb, PushedFrameReachesTheUsbDisplayBitIdenticalToTheSimulatedTarget) {
  auto device = plug("epd4-800x480");
  const std::string in = (dir / "in.pgm").string();
  const testing::CommandResult usb = testing::run_phosphor("push " + in + " --to usb --display epd4-800x480 --method ordered2");
  ASSERT_EQ(usb.exit_code, 0) << usb.output;
  EXPECT_NE(usb.output.find("push: usb:1d50:614d, 800x480, 4 levels"), std::string::npos) << usb.output;
  EXPECT_NE(usb.output.find("frame 1/1  delivered 1"), std::string::npos) << usb.output;

  const testing::CommandResult sim = testing::run_phosphor("push " + in + " --to sim:epd4-800x480 --method ordered2 --out " + (dir / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const Frame<uint16_t> expected = read_pnm((dir / "sim" / "levels.pgm").string()).samples;
  std::lock_guard lock(bridge.device_mutex());
  const LevelFrame& got = device->display().levels();
  ASSERT_EQ(got.width(), expected.width());
  ASSERT_EQ(got.height(), expected.height());
  size_t differing = 0, levels_seen[4] = {};
  for (int y = 0; y < got.height(); ++y) {
    for (int x = 0; x < got.width(); ++x) {
      differing += got.at(x, y) != expected.at(x, y);
      ++levels_seen[got.at(x, y) & 3];
    }
  }
  EXPECT_EQ(differing, 0u);
  for (size_t n : levels_seen) EXPECT_GT(n, 0u);
}

TEST_F(PushUsb, SequenceAtAFrameRateReportsProgress) {
  plug("ssd1306-128x64");
  const std::string in = (dir / "in.pgm").string();
  const testing::CommandResult r = testing::run_phosphor("push " + in + " " + in + " --to usb:1d50:614d --fps 50 --repeat 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frame 6/6"), std::string::npos) << r.output;
  // The same picture six times: one delivery; the other five are either unchanged or, on a slow
  // machine (sanitizers, load), coalesced into a later frame while one is in flight. Which of the
  // two is timing; that none is delivered again or lost is the property.
  std::smatch m;
  const std::regex counts(R"(frame 6/6\s+delivered (\d+)\s+unchanged (\d+)\s+coalesced (\d+)\s+failed (\d+))");
  ASSERT_TRUE(std::regex_search(r.output, m, counts)) << r.output;
  EXPECT_EQ(std::stoi(m[1]), 1) << r.output;
  EXPECT_EQ(std::stoi(m[2]) + std::stoi(m[3]), 5) << r.output;
  EXPECT_EQ(std::stoi(m[4]), 0) << r.output;
}

TEST_F(PushUsb, ListDevicesShowsTheDisplayAndHowToReachIt) {
  plug("crt256-1024x768");
  const testing::CommandResult r = testing::run_phosphor("list devices");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("usb   001:002 1d50:614d  \"phosphor phosphor GUD crt256-1024x768\""), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("GUD display 1024x768 R8, buffer 786432 B  --to usb:1d50:614d"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--to sim:epd4-800x480"), std::string::npos) << r.output;
}

TEST_F(PushUsb, NoMatchingDeviceIsANamedErrorWithNonZeroExit) {
  plug("ssd1306-128x64");
  const testing::CommandResult r = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to usb:1209:0001");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("PHOSPHOR_ERROR_NOT_FOUND"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("phosphor list devices"), std::string::npos) << r.output;
}

TEST_F(PushUsb, DisplayOfTheWrongSizeIsRefusedWithTheFix) {
  plug("ssd1306-128x64");
  const testing::CommandResult r = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to usb --display epd4-800x480");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("the device's mode is 128x64"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace phosphor
