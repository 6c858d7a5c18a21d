#include "sim/usb/usb_device.h"

#include <gtest/gtest.h>

namespace phosphor::sim::usb {
namespace {

Descriptors sample() {
  DescriptorBuilder b(0x1d50, 0x614d, 0x0100);
  b.strings("maker", "display", "S1");
  DescriptorBuilder::Interface i;
  i.endpoints = {{0x03, 2, 512}};
  b.add_interface(i);
  return b.build();
}

TEST(DescriptorBuilder, DeviceDescriptorFieldsAreLittleEndian) {
  const Descriptors d = sample();
  ASSERT_EQ(d.device.size(), 18u);
  EXPECT_EQ(d.device[0], 18);
  EXPECT_EQ(d.device[1], 1);
  EXPECT_EQ(d.device[8], 0x50);
  EXPECT_EQ(d.device[9], 0x1d);
  EXPECT_EQ(d.vendor_id(), 0x1d50);
  EXPECT_EQ(d.product_id(), 0x614d);
  EXPECT_EQ(d.device[14], 1);  // iManufacturer
  EXPECT_EQ(d.device[16], 3);  // iSerialNumber
}

TEST(DescriptorBuilder, ConfigurationTotalLengthCountsEveryDescriptor) {
  const Descriptors d = sample();
  ASSERT_EQ(d.configuration.size(), 9u + 9u + 7u);
  EXPECT_EQ(d.configuration[2] | (d.configuration[3] << 8), 25);
  EXPECT_EQ(d.interface_count(), 1);
  EXPECT_EQ(d.configuration[9 + 5], 0xff);       // vendor class
  EXPECT_EQ(d.configuration[18 + 2], 0x03);      // endpoint address
  EXPECT_EQ(d.configuration[18 + 4], 0x00);      // wMaxPacketSize low byte of 512
  EXPECT_EQ(d.configuration[18 + 5], 0x02);
}

TEST(StandardRequests, AnswersDescriptorsAndStallsUnknownOnes) {
  const Descriptors d = sample();
  ControlResult r;
  SetupPacket s{0x80, 0x06, 0x0300, 0, 255};
  ASSERT_TRUE(answer_standard_request(d, s, r));
  EXPECT_EQ(r.data, (std::vector<uint8_t>{4, 3, 0x09, 0x04}));
  s.value = 0x0302;
  ASSERT_TRUE(answer_standard_request(d, s, r));
  EXPECT_EQ(r.data, (std::vector<uint8_t>{16, 3, 'd', 0, 'i', 0, 's', 0, 'p', 0, 'l', 0, 'a', 0, 'y', 0}));
  s.value = 0x0309;  // no such string
  ASSERT_TRUE(answer_standard_request(d, s, r));
  EXPECT_EQ(r.status, TransferStatus::kStall);
  s = {0x81, 0x06, 0x2200, 0, 64};  // interface recipient (HID report): not standard's business
  EXPECT_FALSE(answer_standard_request(d, s, r));
  s = {0xc1, 0x01, 0, 0, 30};  // vendor
  EXPECT_FALSE(answer_standard_request(d, s, r));
}

TEST(StringDescriptor, IsCappedAtTheDescriptorLimit) {
  const std::vector<uint8_t> s = string_descriptor(std::string(300, 'x'));
  EXPECT_EQ(s.size(), 254u);
  EXPECT_EQ(s[0], 254);
}

TEST(SetupPacket, RoundTripsThroughWireBytes) {
  const uint8_t wire[8] = {0xc1, 0x55, 0x02, 0x01, 0x00, 0x00, 0x00, 0x0c};
  const SetupPacket s = SetupPacket::parse(wire);
  EXPECT_EQ(s.value, 0x0102);
  EXPECT_EQ(s.length, 0x0c00);
  EXPECT_TRUE(s.device_to_host());
  EXPECT_EQ(s.type(), kRequestTypeVendor);
  EXPECT_EQ(s.recipient(), 1);
  uint8_t back[8];
  s.serialize(back);
  EXPECT_EQ(std::vector<uint8_t>(back, back + 8), std::vector<uint8_t>(wire, wire + 8));
}

}  // namespace
}  // namespace phosphor::sim::usb
