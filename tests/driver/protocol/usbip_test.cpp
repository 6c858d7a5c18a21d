#include "driver/protocol/usbip.h"

#include <gtest/gtest.h>

#include <cerrno>

namespace phosphor::usbip {
namespace {

// Byte offsets below are those of Documentation/usb/usbip_protocol.rst.
TEST(UsbipCmdSubmit, SerializesToTheFortyEightBigEndianBytesOfTheWire) {
  CmdSubmit c;
  c.basic.seqnum = 0x01020304;
  c.basic.devid = (1u << 16) | 2;
  c.basic.direction = kDirIn;
  c.basic.ep = 0;
  c.transfer_buffer_length = 30;
  c.setup[0] = 0xc1;
  c.setup[1] = 0x01;
  c.setup[6] = 30;
  std::vector<uint8_t> b;
  append(b, c);
  const std::vector<uint8_t> expect = {0, 0, 0, 1,    1, 2, 3, 4,    0, 1, 0, 2,    0, 0, 0, 1,    0, 0, 0, 0,
                                       0, 0, 0, 0,    0, 0, 0, 30,   0, 0, 0, 0,    0xff, 0xff, 0xff, 0xff,
                                       0, 0, 0, 0,    0xc1, 1, 0, 0, 0, 0, 30, 0};
  EXPECT_EQ(b, expect);
  const CmdSubmit back = parse_cmd_submit(b.data());
  EXPECT_EQ(back.basic.command, kCmdSubmit);
  EXPECT_EQ(back.basic.seqnum, 0x01020304u);
  EXPECT_EQ(back.basic.devid, 0x00010002u);
  EXPECT_EQ(back.transfer_buffer_length, 30u);
  EXPECT_EQ(back.number_of_packets, kNotIsochronous);
  EXPECT_EQ(back.setup[6], 30);
}

TEST(UsbipRetSubmit, CarriesANegativeStatusAndTheActualLength) {
  RetSubmit r;
  r.basic.seqnum = 7;
  r.status = -EPIPE;
  r.actual_length = 0x1234;
  std::vector<uint8_t> b;
  append(b, r);
  ASSERT_EQ(b.size(), kHeaderSize);
  EXPECT_EQ(b[3], kRetSubmit);
  EXPECT_EQ(b[20], 0xff);  // -32 in two's complement, big-endian
  EXPECT_EQ(b[23], 0xe0);
  EXPECT_EQ(b[26], 0x12);
  EXPECT_EQ(b[27], 0x34);
  const RetSubmit back = parse_ret_submit(b.data());
  EXPECT_EQ(back.basic.seqnum, 7u);
  EXPECT_EQ(back.status, -EPIPE);
  EXPECT_EQ(back.actual_length, 0x1234u);
}

TEST(UsbipUnlink, CommandAndReplyRoundTrip) {
  CmdUnlink c;
  c.basic.seqnum = 9;
  c.unlink_seqnum = 5;
  RetUnlink r;
  r.basic.seqnum = 9;
  r.status = -ECONNRESET;
  std::vector<uint8_t> b;
  append(b, c);
  append(b, r);
  ASSERT_EQ(b.size(), 2 * kHeaderSize);
  EXPECT_EQ(parse_basic(b.data()).command, kCmdUnlink);
  EXPECT_EQ(parse_cmd_unlink(b.data()).unlink_seqnum, 5u);
  EXPECT_EQ(parse_basic(b.data() + kHeaderSize).command, kRetUnlink);
  EXPECT_EQ(parse_ret_unlink(b.data() + kHeaderSize).status, -ECONNRESET);
}

TEST(UsbipDeviceRecord, IsThreeHundredTwelveBytesWithBoundedStrings) {
  DeviceRecord d;
  d.path = std::string(300, 'p');  // longer than the field: cut, still NUL-terminated
  d.busid = "1-1";
  d.busnum = 1;
  d.devnum = 2;
  d.speed = 3;
  d.vendor = 0x1d50;
  d.product = 0x614d;
  d.bcd_device = 0x0100;
  d.configuration_value = 1;
  d.num_configurations = 1;
  d.num_interfaces = 1;
  std::vector<uint8_t> b;
  append(b, OpHeader{kProtocolVersion, kOpRepImport, 0});
  append(b, d);
  ASSERT_EQ(b.size(), kOpHeaderSize + kDeviceRecordSize);
  const OpHeader h = parse_op_header(b.data());
  EXPECT_EQ(h.version, 0x0111);
  EXPECT_EQ(h.code, kOpRepImport);
  EXPECT_EQ(b[kOpHeaderSize + 255], 0);
  EXPECT_EQ(b[kOpHeaderSize + 300], 0x1d);
  const DeviceRecord back = parse_device_record(b.data() + kOpHeaderSize);
  EXPECT_EQ(back.path, std::string(255, 'p'));
  EXPECT_EQ(back.busid, "1-1");
  EXPECT_EQ(back.vendor, 0x1d50);
  EXPECT_EQ(back.product, 0x614d);
  EXPECT_EQ(back.speed, 3u);
  EXPECT_EQ(back.num_interfaces, 1);

  std::vector<uint8_t> i;
  append(i, InterfaceRecord{0xff, 0, 0});
  append_device_count(i, 1);
  append_busid(i, "1-1");
  ASSERT_EQ(i.size(), kInterfaceRecordSize + 4 + kBusidSize);
  EXPECT_EQ(parse_interface_record(i.data()).interface_class, 0xff);
  EXPECT_EQ(parse_device_count(i.data() + kInterfaceRecordSize), 1u);
}

}  // namespace
}  // namespace phosphor::usbip
