// The real hidapi-libusb (and libusb) against the simulated HID bitmapped display,
// attached through umockdev's usbdevfs emulation (sim/bridge). Nothing here is mocked
// on the host side: enumeration, hid_open_path, GET_REPORT, interrupt OUT writes and
// SET_REPORT are the libraries' own code paths.
#include "driver/hid/hidapi_transport.h"

#include <gtest/gtest.h>
#include <hidapi/hidapi.h>

#include <chrono>
#include <random>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/hid/usb_hid_interface.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/hid/hid_usb_display.h"

namespace phosphor::hid {
namespace {

DisplaySpec spec(int w, int h, int levels, int bpp, const std::string& name = "hid-sim") {
  DisplaySpec d;
  d.name = name;
  d.width = w;
  d.height = h;
  d.levels = LevelTable::linear(levels);
  d.layout = FramebufferLayout{bpp, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
  return d;
}

LevelFrame pattern(int w, int h, int levels, uint32_t seed) {
  std::mt19937 rng(seed);
  LevelFrame f(w, h, 1);
  for (auto& v : f.samples()) v = static_cast<uint8_t>(rng() % levels);
  return f;
}

class HidapiTransportTest : public ::testing::Test {
 protected:
  void TearDown() override {
    transport.reset();
    hid_exit();  // hidapi keeps one libusb context per process; start each test afresh
  }

  // Plugs a simulated display and returns its hidapi path.
  std::string plug(sim::HidDisplayConfig config, sim::HidUsbOptions options = {}) {
    display = std::make_shared<sim::HidUsbDisplay>(std::move(config), options);
    node = bridge.plug(display);
    const auto devices = list_hid_devices();
    if (devices.size() != 1) {
      ADD_FAILURE() << devices.size() << " HID devices seen";
      return "";
    }
    return devices[0].path;
  }
  sim::HidDisplayConfig config(int w, int h, int levels, int bpp) {
    sim::HidDisplayConfig c;
    c.spec = spec(w, h, levels, bpp);
    return c;
  }
  LevelFrame received() {
    std::lock_guard<std::mutex> lock(bridge.device_mutex());
    return display->device().stored_values();
  }
  uint64_t blits() {
    std::lock_guard<std::mutex> lock(bridge.device_mutex());
    return display->device().blits();
  }
  template <typename F>
  void with_device(F f) {
    std::lock_guard<std::mutex> lock(bridge.device_mutex());
    f(*display);
  }
  Error open_error(const std::string& path, const HidOptions& options = {}) {
    try {
      transport = HidapiTransport::open(path, options);
    } catch (const Error& e) {
      return e;
    }
    ADD_FAILURE() << "opened but should have failed";
    return Error(ErrorCode::kOk, "");
  }

  sim::bridge::UmockdevBridge bridge;
  std::shared_ptr<sim::HidUsbDisplay> display;
  std::string node;
  std::unique_ptr<HidapiTransport> transport;
};

TEST_F(HidapiTransportTest, ListsTheSimulatedDisplay) {
  const std::string path = plug(config(128, 64, 2, 1));
  const auto devices = list_hid_devices();
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].path, path);
  EXPECT_EQ(devices[0].vendor_id, 0x1209);
  EXPECT_EQ(devices[0].product_id, 0x0005);
  EXPECT_EQ(devices[0].product, "simulated HID bitmapped display");
}

TEST_F(HidapiTransportTest, DiscoversTheDisplayFromItsReportDescriptor) {
  const std::string path = plug(config(128, 64, 2, 1));
  transport = HidapiTransport::open(path);
  EXPECT_EQ(transport->name(), "hid:" + path);
  EXPECT_EQ(transport->display().width, 128);
  EXPECT_EQ(transport->display().height, 64);
  EXPECT_EQ(transport->display().level_count(), 2);
  EXPECT_EQ(transport->bits_per_pixel(), 1);
  EXPECT_EQ(transport->blit_capacity(), 256u);
  EXPECT_TRUE(transport->has_brightness());
}

TEST_F(HidapiTransportTest, EmptyPathFindsTheFirstDisplay) {
  const std::string path = plug(config(64, 32, 2, 1));
  transport = HidapiTransport::open("");
  EXPECT_EQ(transport->name(), "hid:" + path);
}

// Done-when: a frame reaches the simulated display through real hidapi bit-identical.
TEST_F(HidapiTransportTest, FrameArrivesBitIdenticalAtEveryDepth) {
  struct Case { int w, h, levels, bpp; };
  for (const Case c : {Case{128, 64, 2, 1}, Case{96, 40, 4, 2}, Case{70, 30, 16, 4}, Case{64, 48, 256, 8}}) {
    SCOPED_TRACE(c.bpp);
    const std::string path = plug(config(c.w, c.h, c.levels, c.bpp));
    transport = HidapiTransport::open(path, HidOptions{spec(c.w, c.h, c.levels, c.bpp)});
    const LevelFrame frame = pattern(c.w, c.h, c.levels, static_cast<uint32_t>(c.bpp));
    const Status s = transport->push(frame, Rect{0, 0, c.w, c.h});
    ASSERT_TRUE(s.ok()) << s.to_string();
    EXPECT_EQ(received(), frame);
    // And the display model holds the same framebuffer bytes the host would encode.
    with_device([&](sim::HidUsbDisplay& d) { EXPECT_EQ(d.device().model().framebuffer(), encode(d.device().spec(), frame)); });
    transport.reset();
    bridge.unplug(node);
    hid_exit();
  }
}

TEST_F(HidapiTransportTest, BlitsAreChunkedToTheReportSize) {
  sim::HidDisplayConfig c = config(128, 64, 2, 1);
  c.blit_capacity = 64;  // 4 rows of 16 bytes per report
  const std::string path = plug(c);
  transport = HidapiTransport::open(path);
  ASSERT_TRUE(transport->push(pattern(128, 64, 2, 1), Rect{0, 0, 128, 64}).ok());
  EXPECT_EQ(transport->stats().reports, 16u);
  EXPECT_EQ(blits(), 16u);
  EXPECT_EQ(transport->stats().bytes, 16u * (1 + 8 + 64));
}

TEST_F(HidapiTransportTest, OutputReportsBySetReportWithoutAnOutEndpoint) {
  sim::HidUsbOptions o;
  o.interrupt_out = false;
  const std::string path = plug(config(32, 16, 2, 1), o);
  transport = HidapiTransport::open(path);
  const LevelFrame frame = pattern(32, 16, 2, 9);
  ASSERT_TRUE(transport->push(frame, Rect{0, 0, 32, 16}).ok());
  EXPECT_EQ(received(), frame);
}

TEST_F(HidapiTransportTest, OnlyTheDamagedAreaIsSent) {
  const std::string path = plug(config(128, 64, 2, 1));
  transport = HidapiTransport::open(path);
  LevelFrame frame = pattern(128, 64, 2, 2);
  ASSERT_TRUE(transport->push(frame, Rect{0, 0, 128, 64}).ok());
  const uint64_t full_reports = transport->stats().reports;

  LevelFrame next = frame;
  next.at(10, 20) ^= 1;
  next.at(13, 22) ^= 1;
  const auto d = damage(frame, next);
  ASSERT_TRUE(d.has_value());
  ASSERT_TRUE(transport->push(next, *d).ok());
  EXPECT_EQ(transport->stats().reports, full_reports + 1);
  EXPECT_EQ(transport->stats().pixels, 128u * 64 + 4 * 3);  // the 4x3 damage rectangle only
  EXPECT_EQ(received(), next);

  // Unchanged frames send nothing.
  ASSERT_TRUE(transport->push(next, Rect{}).ok());
  EXPECT_EQ(transport->stats().reports, full_reports + 1);
}

TEST_F(HidapiTransportTest, BrightnessWhereOffered) {
  std::string path = plug(config(32, 16, 2, 1));
  transport = HidapiTransport::open(path);
  ASSERT_TRUE(transport->set_brightness(40).ok());
  with_device([](sim::HidUsbDisplay& d) { EXPECT_EQ(d.device().brightness(), 40); });
  EXPECT_EQ(transport->set_brightness(140).code, ErrorCode::kInvalidInput);

  transport.reset();
  bridge.unplug(node);
  hid_exit();
  sim::HidDisplayConfig c = config(32, 16, 2, 1);
  c.brightness = false;
  path = plug(c);
  transport = HidapiTransport::open(path);
  EXPECT_FALSE(transport->has_brightness());
  EXPECT_EQ(transport->set_brightness(50).code, ErrorCode::kUnsupported);
}

TEST_F(HidapiTransportTest, DisplaySpecMustMatchTheDevice) {
  const std::string path = plug(config(128, 64, 2, 1));
  EXPECT_EQ(open_error(path, HidOptions{spec(640, 480, 2, 1)}).code(), ErrorCode::kInvalidInput);
  hid_exit();
  EXPECT_EQ(open_error(path, HidOptions{spec(128, 64, 4, 2)}).code(), ErrorCode::kInvalidInput);
}

TEST_F(HidapiTransportTest, WrongFrameIsRefusedBeforeSending) {
  const std::string path = plug(config(32, 16, 2, 1));
  transport = HidapiTransport::open(path);
  EXPECT_EQ(transport->push(LevelFrame(16, 16, 1), Rect{0, 0, 16, 16}).code, ErrorCode::kInvalidInput);
  LevelFrame bad(32, 16, 1);
  bad.at(0, 0) = 2;
  EXPECT_EQ(transport->push(bad, Rect{0, 0, 32, 16}).code, ErrorCode::kInvalidInput);
  EXPECT_EQ(blits(), 0u);
}

TEST_F(HidapiTransportTest, UnknownPathIsNotFound) {
  plug(config(32, 16, 2, 1));
  EXPECT_EQ(open_error("1-9:1.0").code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace phosphor::hid
