// The simulated HID display as a USB device, exercised at the USB request level (the
// umockdev tests in tests/driver/hid drive the same object through real hidapi).
#include "sim/hid/hid_usb_display.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "driver/usb/libusb_error.h"

namespace phosphor::sim {
namespace {

HidDisplayConfig config() {
  HidDisplayConfig c;
  c.spec.name = "t";
  c.spec.width = 64;
  c.spec.height = 32;
  c.spec.levels = LevelTable::linear(2);
  c.spec.layout = FramebufferLayout{1, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
  return c;
}

usb::SetupPacket setup(uint8_t type, uint8_t request, uint16_t value, uint16_t index, uint16_t length) {
  usb::SetupPacket s;
  s.request_type = type;
  s.request = request;
  s.value = value;
  s.index = index;
  s.length = length;
  return s;
}

TEST(HidUsbDisplay, ConfigurationDeclaresAHidInterfaceWithItsReportDescriptorLength) {
  HidUsbDisplay d(config());
  const auto& c = d.descriptors().configuration;
  // config (9) + interface (9) + HID (9) + two endpoints (7 each)
  ASSERT_EQ(c.size(), 41u);
  EXPECT_EQ(c[9 + 5], 0x03);  // bInterfaceClass HID
  EXPECT_EQ(c[18 + 1], 0x21);  // HID descriptor
  const size_t length = c[18 + 7] | (c[18 + 8] << 8);
  EXPECT_EQ(length, d.device().report_descriptor().size());
}

TEST(HidUsbDisplay, AnswersReportDescriptorAndFeatureRequests) {
  HidUsbDisplay d(config());
  const auto r = d.control(setup(0x81, 0x06, 0x2200, 0, 4096), {});
  ASSERT_EQ(r.status, usb::TransferStatus::kOk);
  EXPECT_EQ(r.data, d.device().report_descriptor());
  const auto f = d.control(setup(0xA1, 0x01, 0x0300 | kHidFeatureAttributesId, 0, 8), {});
  ASSERT_EQ(f.status, usb::TransferStatus::kOk);
  ASSERT_EQ(f.data.size(), 8u);
  EXPECT_EQ(f.data[0], kHidFeatureAttributesId);  // the ID leads the data stage
  EXPECT_EQ(f.data[1], 64);
  EXPECT_EQ(f.data[3], 32);
  // An unknown report stalls.
  EXPECT_EQ(d.control(setup(0xA1, 0x01, 0x0309, 0, 8), {}).status, usb::TransferStatus::kStall);
}

TEST(HidUsbDisplay, FaultsFireOnceOnTheNamedTransfer) {
  HidUsbDisplay d(config());
  d.faults().blit = HidUsbFault::kStall;
  d.faults().blit_after = 1;
  std::vector<uint8_t> report(1 + 8 + 256, 0);
  report[0] = kHidOutputBlitId;
  EXPECT_EQ(d.transfer_out(0x02, report).status, usb::TransferStatus::kOk);
  EXPECT_EQ(d.transfer_out(0x02, report).status, usb::TransferStatus::kStall);
  EXPECT_EQ(d.transfer_out(0x02, report).status, usb::TransferStatus::kOk);
  EXPECT_EQ(d.device().blits(), 2u);
  d.faults().blit = HidUsbFault::kShort;
  d.faults().short_bytes = 10;
  EXPECT_EQ(d.transfer_out(0x02, report).actual, 10u);
}

TEST(HidUsbDisplay, TheShippedUdevRuleCoversTheDefaultId) {
  const char* root = std::getenv("PHOSPHOR_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  std::ifstream in(std::string(root) + "/" + phosphor::usb::kUdevRulePath);
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const HidUsbOptions defaults;
  char line[128];
  std::snprintf(line, sizeof line, "ATTR{idVendor}==\"%04x\", ATTR{idProduct}==\"%04x\", TAG+=\"uaccess\"",
                defaults.vendor_id, defaults.product_id);
  EXPECT_NE(text.str().find(line), std::string::npos) << line;
}

}  // namespace
}  // namespace phosphor::sim
