// `phosphor push --to hid[:PATH]` and `phosphor list devices` as a user runs them, against
// the simulated HID bitmapped display on umockdev's emulated bus: the phosphor process
// uses the real hidapi-libusb, and the display (answered from this test process) must
// hold exactly the levels `--to sim:` produces for the same input.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "driver/presets.h"
#include "io/image_io.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/hid/hid_usb_display.h"
#include "tests/cli/cli_runner.h"
#include "tests/driver/hid/descriptors.h"

namespace phosphor {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void write_pgm(const fs::path& path, bool inverted) {
  // A grey ramp with a bright square: every level of a four-level display occurs.
  std::ofstream pgm(path, std::ios::binary);
  const int w = 160, h = 96;
  pgm << "P5 " << w << " " << h << " 255\n";
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int v = (x > 60 && x < 90 && y > 30 && y < 60) ? 255 : x * 255 / (w - 1);
      pgm.put(static_cast<char>(inverted ? 255 - v : v));
    }
  }
}

class PushHid : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("phosphor-push-hid-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    write_pgm(dir / "in.pgm", false);
    write_pgm(dir / "inverted.pgm", true);
  }
  void TearDown() override { fs::remove_all(dir); }

  // Plugs the simulated HID display as the preset's size and levels, at the preset's bit
  // depth (rows of MSB-first pixels: the HID Blit Data convention).
  std::shared_ptr<sim::HidUsbDisplay> plug(const std::string& preset, uint32_t blit_capacity = 256) {
    sim::HidDisplayConfig c;
    c.spec = find_display_preset(preset);
    c.spec.layout = FramebufferLayout{c.spec.layout.bits_per_pixel, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
    c.blit_capacity = blit_capacity;
    auto display = std::make_shared<sim::HidUsbDisplay>(c);
    bridge.plug(display);
    return display;
  }
  // A HID interface that is not a display: a boot keyboard.
  void plug_keyboard() {
    sim::HidDisplayConfig c;
    c.spec = find_display_preset("ssd1306-128x64");
    c.descriptor_override = hid::testing::boot_keyboard();
    sim::HidUsbOptions o;
    o.product_id = 0x0006;
    bridge.plug(std::make_shared<sim::HidUsbDisplay>(c, o));
  }

  // The levels `phosphor push --to sim:PRESET` shows for `input`.
  Frame<uint16_t> simulated(const std::string& input, const std::string& preset) {
    const fs::path out = dir / ("sim-" + preset);
    const testing::CommandResult r = testing::run_phosphor("push " + input + " --to sim:" + preset + " --method ordered2 --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read_pnm((out / "levels.pgm").string()).samples;
  }

  size_t differing(const sim::HidUsbDisplay& display, const Frame<uint16_t>& expected) {
    std::lock_guard lock(bridge.device_mutex());
    const LevelFrame& got = display.device().stored_values();
    EXPECT_EQ(got.width(), expected.width());
    EXPECT_EQ(got.height(), expected.height());
    if (got.width() != expected.width() || got.height() != expected.height()) return SIZE_MAX;
    size_t n = 0;
    for (int y = 0; y < got.height(); ++y)
      for (int x = 0; x < got.width(); ++x) n += got.at(x, y) != expected.at(x, y);
    return n;
  }

  void expect_bit_identical(const std::string& preset, uint32_t blit_capacity);

  sim::bridge::UmockdevBridge bridge;
  fs::path dir;
};

// Done-when: a frame rendered by the host reaches the HID display bit-identical.
void PushHid::expect_bit_identical(const std::string& preset, uint32_t blit_capacity) {
  auto display = plug(preset, blit_capacity);
  const std::string in = (dir / "in.pgm").string();
  const testing::CommandResult r = testing::run_phosphor("push " + in + " --to hid --display " + preset + " --method ordered2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "push: hid:1-2:1.0")) << r.output;
  EXPECT_TRUE(contains(r.output, "frame 1/1  delivered 1")) << r.output;
  EXPECT_EQ(differing(*display, simulated(in, preset)), 0u);
  std::lock_guard lock(bridge.device_mutex());
  EXPECT_GT(display->device().blits(), 0u);
}

TEST_F(PushHid, PushedFrameArrivesBitIdenticalAtOneBitPerPixel) { expect_bit_identical("ssd1306-128x64", 256); }

TEST_F(PushHid, PushedFrameArrivesBitIdenticalAtTwoBitsPerPixel) { expect_bit_identical("epd4-800x480", 4096); }

TEST_F(PushHid, NamedPathReachesThatDisplay) {
  plug_keyboard();                         // 1-2:1.0
  auto display = plug("ssd1306-128x64");  // 1-3:1.0
  const std::string in = (dir / "in.pgm").string();
  const testing::CommandResult r = testing::run_phosphor("push " + in + " --to hid:1-3:1.0 --display ssd1306-128x64");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "push: hid:1-3:1.0, 128x64, 2 levels")) << r.output;
  EXPECT_EQ(differing(*display, simulated(in, "ssd1306-128x64")), 0u);
}

TEST_F(PushHid, SequenceAtAFrameRateReportsProgress) {
  auto display = plug("ssd1306-128x64");
  const std::string a = (dir / "in.pgm").string(), b = (dir / "inverted.pgm").string();
  const testing::CommandResult r = testing::run_phosphor("push " + a + " " + b + " --to hid --display ssd1306-128x64 --fps 50 --repeat 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "frame 6/6")) << r.output;
  EXPECT_TRUE(contains(r.output, "failed 0")) << r.output;
  EXPECT_TRUE(contains(r.output, " fps")) << r.output;
  // Every frame differs from the one before, so each was delivered or coalesced into a
  // later one; the last one is on the display.
  EXPECT_EQ(differing(*display, simulated(b, "ssd1306-128x64")), 0u);
}

TEST_F(PushHid, ListDevicesShowsBitmappedDisplaysAndOtherHidInterfaces) {
  plug("epd4-800x480", 4096);  // 1-2:1.0
  plug_keyboard();              // 1-3:1.0
  const testing::CommandResult r = testing::run_phosphor("list devices");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "hid   1-2:1.0 1209:0005  \"phosphor simulated HID bitmapped display\"  HID bitmapped "
                              "display 800x480, 2 bpp, 4096 B per blit, brightness  --to hid:1-2:1.0"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "hid   1-3:1.0 1209:0006  \"phosphor simulated HID bitmapped display\"  not a bitmapped "
                              "display"))
      << r.output;
}

TEST_F(PushHid, NoHidDeviceIsANamedErrorWithNonZeroExit) {
  const testing::CommandResult r = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to hid");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "PHOSPHOR_ERROR_NOT_FOUND")) << r.output;
  EXPECT_TRUE(contains(r.output, "no HID Auxiliary Display found (no HID interfaces at all)")) << r.output;
  EXPECT_TRUE(contains(r.output, "phosphor list devices")) << r.output;
}

TEST_F(PushHid, OnlyOtherHidDevicesIsANamedErrorSayingWhatWasPassedOver) {
  plug_keyboard();
  const testing::CommandResult r = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to hid");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "PHOSPHOR_ERROR_NOT_FOUND")) << r.output;
  EXPECT_TRUE(contains(r.output, "1-2:1.0 is not a bitmapped display")) << r.output;
}

TEST_F(PushHid, PathOfSomethingElseIsRefused) {
  plug_keyboard();
  const testing::CommandResult wrong = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to hid:1-2:1.0");
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_TRUE(contains(wrong.output, "PHOSPHOR_ERROR_UNSUPPORTED")) << wrong.output;
  EXPECT_TRUE(contains(wrong.output, "HID device 1-2:1.0")) << wrong.output;
  EXPECT_TRUE(contains(wrong.output, "bitmapped displays only")) << wrong.output;

  const testing::CommandResult missing = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to hid:1-9:1.0");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_TRUE(contains(missing.output, "PHOSPHOR_ERROR_NOT_FOUND")) << missing.output;
  EXPECT_TRUE(contains(missing.output, "no HID interface at path '1-9:1.0'")) << missing.output;
}

TEST_F(PushHid, DisplayOfTheWrongSizeIsRefusedWithTheFix) {
  plug("ssd1306-128x64");
  const testing::CommandResult r = testing::run_phosphor("push " + (dir / "in.pgm").string() + " --to hid --display epd4-800x480");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(contains(r.output, "the device is 128x64 but display 'epd4-800x480' is 800x480")) << r.output;
}

// Without phosphor's udev rule a user cannot open /dev/bus/usb/*: phosphor says so and
// names the rule. The device node gets the root-only 0600 such a system gives it, the
// rest of the testbed stays usable, and phosphor runs as 'nobody'.
TEST_F(PushHid, PermissionDeniedNamesTheUdevRule) {
  plug("ssd1306-128x64");
  const fs::path root = bridge.root_dir();
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_symlink()) ::chmod(e.path().c_str(), e.is_directory() ? 0777 : 0666);
  }
  ::chmod(root.c_str(), 0777);
  ::chmod(dir.c_str(), 0777);
  ::chmod((dir / "in.pgm").c_str(), 0644);
  ASSERT_EQ(::chmod((root / "dev/bus/usb/001/002").c_str(), 0600), 0);
  for (const std::string to : {"hid", "hid:1-2:1.0"}) {
    const testing::CommandResult r = testing::run_command("setpriv --reuid=65534 --regid=65534 --clear-groups " + std::string(PHOSPHOR_BIN) +
                             " push " + (dir / "in.pgm").string() + " --to " + to);
    EXPECT_NE(r.exit_code, 0) << to;
    EXPECT_TRUE(contains(r.output, "PHOSPHOR_ERROR_ACCESS")) << to << ": " << r.output;
    EXPECT_TRUE(contains(r.output, "udev/70-phosphor.rules")) << to << ": " << r.output;
  }
}

}  // namespace
}  // namespace phosphor
