// Faults through the umockdev path: the simulated HID display misbehaves on the wire
// (stall, timeout, disconnect mid-frame, short transfer) or answers with hostile data
// (malformed or oversized report descriptor, impossible feature replies), and the real
// hidapi-libusb host code must come back with a named error or recover, never crash.
#include <gtest/gtest.h>
#include <hidapi/hidapi.h>

#include <chrono>
#include <random>

#include "driver/error.h"
#include "driver/hid/hidapi_transport.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/hid/hid_usb_display.h"

namespace phosphor::hid {
namespace {

using sim::HidUsbFault;

DisplaySpec spec(int w, int h) {
  DisplaySpec d;
  d.name = "hid-fault";
  d.width = w;
  d.height = h;
  d.levels = LevelTable::linear(2);
  d.layout = FramebufferLayout{1, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
  return d;
}

LevelFrame pattern(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  LevelFrame f(w, h, 1);
  for (auto& v : f.samples()) v = static_cast<uint8_t>(rng() & 1);
  return f;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class HidapiFaultTest : public ::testing::Test {
 protected:
  void TearDown() override {
    transport.reset();
    hid_exit();
  }
  std::string plug(sim::HidDisplayConfig config, sim::HidUsbOptions options = {}, sim::bridge::PlugOptions plug = {}) {
    display = std::make_shared<sim::HidUsbDisplay>(std::move(config), options);
    node = bridge.plug(display, plug);
    const auto devices = list_hid_devices();
    if (devices.size() != 1) {
      ADD_FAILURE() << devices.size() << " HID devices seen";
      return "";
    }
    return devices[0].path;
  }
  sim::HidDisplayConfig config(int w = 128, int h = 64) {
    sim::HidDisplayConfig c;
    c.spec = spec(w, h);
    c.blit_capacity = 128;  // 8 rows per report: a full frame is 8 reports
    return c;
  }
  void open(const std::string& path) { transport = HidapiTransport::open(path); }
  template <typename F>
  void with_device(F f) {
    std::lock_guard<std::mutex> lock(bridge.device_mutex());
    f(*display);
  }
  LevelFrame received() {
    std::lock_guard<std::mutex> lock(bridge.device_mutex());
    return display->device().stored_values();
  }
  Error open_error(const std::string& path) {
    try {
      open(path);
    } catch (const Error& e) {
      return e;
    }
    ADD_FAILURE() << "opened but should have failed";
    return Error(ErrorCode::kOk, "");
  }
  // A frame, its successor differing in a few pixels, and the damage between them.
  void expect_recovery_with_full_resend() {
    const LevelFrame first = pattern(128, 64, 11);
    LevelFrame second = first;
    second.at(1, 1) ^= 1;
    const Status s = transport->push(second, Rect{1, 1, 1, 1});
    ASSERT_TRUE(s.ok()) << s.to_string();
    EXPECT_EQ(received(), second);  // whole frame resent, not just the one pixel
  }

  sim::bridge::UmockdevBridge bridge;
  std::shared_ptr<sim::HidUsbDisplay> display;
  std::string node;
  std::unique_ptr<HidapiTransport> transport;
};

TEST_F(HidapiFaultTest, StallMidFrameIsANamedErrorThenTheNextPushResendsEverything) {
  open(plug(config()));
  with_device([](sim::HidUsbDisplay& d) {
    d.faults().blit = HidUsbFault::kStall;
    d.faults().blit_after = 3;
  });
  const Status s = transport->push(pattern(128, 64, 11), Rect{0, 0, 128, 64});
  EXPECT_EQ(s.code, ErrorCode::kIo);
  EXPECT_TRUE(contains(s.detail, "Blit Report 4 of 8")) << s.detail;
  EXPECT_TRUE(contains(s.detail, "stalled")) << s.detail;
  expect_recovery_with_full_resend();
}

TEST_F(HidapiFaultTest, TimeoutMidFrameIsATimeoutThenRecovers) {
  open(plug(config()));
  with_device([](sim::HidUsbDisplay& d) {
    d.faults().blit = HidUsbFault::kNoResponse;
    d.faults().blit_after = 2;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const Status s = transport->push(pattern(128, 64, 11), Rect{0, 0, 128, 64});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(s.code, ErrorCode::kTimeout) << s.to_string();
  EXPECT_TRUE(contains(s.detail, "Blit Report 3 of 8")) << s.detail;
  EXPECT_LT(ms, 3000);  // hidapi's 1000 ms, not a hang
  expect_recovery_with_full_resend();
}

TEST_F(HidapiFaultTest, DisconnectMidFrameIsNoDeviceAndReplugWorks) {
  open(plug(config()));
  with_device([](sim::HidUsbDisplay& d) {
    d.faults().blit = HidUsbFault::kDisconnect;
    d.faults().blit_after = 5;
  });
  Status s = transport->push(pattern(128, 64, 11), Rect{0, 0, 128, 64});
  EXPECT_EQ(s.code, ErrorCode::kNoDevice) << s.to_string();
  EXPECT_TRUE(contains(s.detail, "Blit Report 6 of 8")) << s.detail;
  EXPECT_FALSE(bridge.plugged(node));
  s = transport->push(pattern(128, 64, 12), Rect{0, 0, 128, 64});
  EXPECT_EQ(s.code, ErrorCode::kNoDevice) << s.to_string();

  // Plugged back in (a fresh device), a new transport delivers the frame.
  transport.reset();
  hid_exit();
  open(plug(config()));
  const LevelFrame frame = pattern(128, 64, 13);
  ASSERT_TRUE(transport->push(frame, Rect{0, 0, 128, 64}).ok());
  EXPECT_EQ(received(), frame);
}

TEST_F(HidapiFaultTest, ShortOutTransferIsNamed) {
  open(plug(config()));
  with_device([](sim::HidUsbDisplay& d) {
    d.faults().blit = HidUsbFault::kShort;
    d.faults().blit_after = 1;
    d.faults().short_bytes = 40;
  });
  const Status s = transport->push(pattern(128, 64, 11), Rect{0, 0, 128, 64});
  EXPECT_EQ(s.code, ErrorCode::kIo);
  EXPECT_TRUE(contains(s.detail, "short transfer")) << s.detail;
  EXPECT_TRUE(contains(s.detail, "40 of 137")) << s.detail;
  expect_recovery_with_full_resend();
}

TEST_F(HidapiFaultTest, StallOnSetReportOutputPath) {
  sim::HidUsbOptions o;
  o.interrupt_out = false;
  open(plug(config(), o));
  with_device([](sim::HidUsbDisplay& d) { d.faults().blit = HidUsbFault::kStall; });
  const Status s = transport->push(pattern(128, 64, 11), Rect{0, 0, 128, 64});
  EXPECT_EQ(s.code, ErrorCode::kIo);
  EXPECT_TRUE(contains(s.detail, "Blit Report 1 of 8")) << s.detail;
  expect_recovery_with_full_resend();
}

TEST_F(HidapiFaultTest, DeviceRefusingItsOwnBlitIsAnError) {
  // A device whose levels do not cover the bit depth refuses values it cannot show.
  sim::HidDisplayConfig c = config();
  c.spec.levels = LevelTable::linear(3);
  c.spec.layout.bits_per_pixel = 2;
  open(plug(c));
  LevelFrame frame(128, 64, 1);
  frame.at(0, 0) = 3;  // valid for the generic 4-level spec the host assumed, not for the device
  const Status s = transport->push(frame, Rect{0, 0, 128, 64});
  EXPECT_EQ(s.code, ErrorCode::kIo) << s.to_string();
}

TEST_F(HidapiFaultTest, FeatureStallAtOpen) {
  const std::string path = plug(config());
  with_device([](sim::HidUsbDisplay& d) { d.faults().feature = HidUsbFault::kStall; });
  const Error e = open_error(path);
  EXPECT_EQ(e.code(), ErrorCode::kIo);
  EXPECT_TRUE(contains(e.what(), "GET_REPORT(Feature 1)")) << e.what();
}

TEST_F(HidapiFaultTest, FeatureTimeoutAtOpen) {
  const std::string path = plug(config());
  with_device([](sim::HidUsbDisplay& d) { d.faults().feature = HidUsbFault::kNoResponse; });
  EXPECT_EQ(open_error(path).code(), ErrorCode::kTimeout);
}

TEST_F(HidapiFaultTest, ShortFeatureReplyAtOpen) {
  const std::string path = plug(config());
  with_device([](sim::HidUsbDisplay& d) {
    d.faults().feature = HidUsbFault::kShort;
    d.faults().short_bytes = 3;
  });
  const Error e = open_error(path);
  EXPECT_EQ(e.code(), ErrorCode::kIo);
  EXPECT_TRUE(contains(e.what(), "short transfer")) << e.what();
}

TEST_F(HidapiFaultTest, MalformedReportDescriptor) {
  sim::HidDisplayConfig c = config();
  std::vector<uint8_t> bad = sim::hid_display_report_descriptor(c);
  bad.resize(bad.size() - 3);  // cut inside the last items: collections left open
  bad.push_back(0x27);         // and a 4-byte item with no data
  c.descriptor_override = bad;
  const Error e = open_error(plug(c));
  EXPECT_EQ(e.code(), ErrorCode::kProtocol);
  EXPECT_TRUE(contains(e.what(), "report descriptor, byte")) << e.what();
}

TEST_F(HidapiFaultTest, OversizedReportDescriptorIsRefusedBeforeReading) {
  sim::HidUsbOptions o;
  o.declared_report_descriptor_length = 60000;
  const Error e = open_error(plug(config(), o));
  EXPECT_EQ(e.code(), ErrorCode::kLimit);
  EXPECT_TRUE(contains(e.what(), "60000 bytes")) << e.what();
}

TEST_F(HidapiFaultTest, ReportDescriptorShorterThanDeclared) {
  sim::HidUsbOptions o;
  o.declared_report_descriptor_length = 400;
  const Error e = open_error(plug(config(), o));
  EXPECT_EQ(e.code(), ErrorCode::kProtocol);
  EXPECT_TRUE(contains(e.what(), "short transfer")) << e.what();
}

TEST_F(HidapiFaultTest, NotADisplay) {
  sim::HidDisplayConfig c = config();
  c.descriptor_override = std::vector<uint8_t>{0x05, 0x01, 0x09, 0x06, 0xA1, 0x01, 0x75, 0x08, 0x95, 0x08,
                                               0x81, 0x02, 0xC0};  // a keyboard-like device
  const Error e = open_error(plug(c));
  EXPECT_EQ(e.code(), ErrorCode::kUnsupported);
  EXPECT_TRUE(contains(e.what(), "Auxiliary Display")) << e.what();
}

// Feature report 1 payload: X (16), Y (16), depth (8), max blit (16).
std::vector<uint8_t> attributes(uint16_t x, uint16_t y, uint8_t depth, uint16_t max_blit) {
  return {static_cast<uint8_t>(x), static_cast<uint8_t>(x >> 8), static_cast<uint8_t>(y), static_cast<uint8_t>(y >> 8),
          depth, static_cast<uint8_t>(max_blit), static_cast<uint8_t>(max_blit >> 8)};
}

TEST_F(HidapiFaultTest, HostileFeatureReplies) {
  struct Case {
    std::vector<uint8_t> reply;
    ErrorCode code;
    const char* says;
  };
  const Case cases[] = {
      {attributes(0, 64, 1, 128), ErrorCode::kProtocol, "Bitmap Size X 0"},
      {attributes(128, 60000, 1, 128), ErrorCode::kProtocol, "Bitmap Size Y 60000"},
      {attributes(4000, 64, 1, 128), ErrorCode::kProtocol, "does not fit the Blit Rectangle"},
      {attributes(128, 64, 3, 128), ErrorCode::kUnsupported, "Bit Depth Format 3"},
      {attributes(128, 64, 0x14, 128), ErrorCode::kUnsupported, "Bit Depth Format 20"},
      {attributes(128, 64, 1, 0), ErrorCode::kProtocol, "Max Blit Size is 0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.says);
    sim::HidDisplayConfig cfg = config();
    cfg.feature_override[sim::kHidFeatureAttributesId] = c.reply;
    const Error e = open_error(plug(cfg));
    EXPECT_EQ(e.code(), c.code) << e.what();
    EXPECT_TRUE(contains(e.what(), c.says)) << e.what();
    transport.reset();
    bridge.unplug(node);
    hid_exit();
  }
}

TEST_F(HidapiFaultTest, MaxBlitSizeLargerThanTheReportIsCappedToTheReport) {
  sim::HidDisplayConfig c = config();
  c.feature_override[sim::kHidFeatureAttributesId] = attributes(128, 64, 1, 60000);
  open(plug(c));
  EXPECT_EQ(transport->blit_capacity(), 128u);
  const LevelFrame frame = pattern(128, 64, 5);
  ASSERT_TRUE(transport->push(frame, Rect{0, 0, 128, 64}).ok());
  EXPECT_EQ(received(), frame);
}

TEST_F(HidapiFaultTest, SmallerMaxBlitSizeIsHonoured) {
  sim::HidDisplayConfig c = config();
  c.feature_override[sim::kHidFeatureAttributesId] = attributes(128, 64, 1, 32);
  open(plug(c));
  EXPECT_EQ(transport->blit_capacity(), 32u);
  const LevelFrame frame = pattern(128, 64, 6);
  ASSERT_TRUE(transport->push(frame, Rect{0, 0, 128, 64}).ok());
  EXPECT_EQ(transport->stats().reports, 32u);  // 2 rows of 16 bytes per report
  EXPECT_EQ(received(), frame);
}

TEST_F(HidapiFaultTest, KernelDriverIsDetachedForAnExplicitPathButNotProbed) {
  sim::bridge::PlugOptions p;
  p.kernel_driver = "usbhid";
  const std::string path = plug(config(), {}, p);
  const Error e = open_error("");
  EXPECT_EQ(e.code(), ErrorCode::kNotFound);
  EXPECT_TRUE(contains(e.what(), path)) << e.what();
  EXPECT_EQ(bridge.kernel_driver(node), "usbhid");

  hid_exit();
  open(path);
  EXPECT_EQ(bridge.kernel_driver(node), "");
  const LevelFrame frame = pattern(128, 64, 7);
  ASSERT_TRUE(transport->push(frame, Rect{0, 0, 128, 64}).ok());
  EXPECT_EQ(received(), frame);
}

}  // namespace
}  // namespace phosphor::hid
