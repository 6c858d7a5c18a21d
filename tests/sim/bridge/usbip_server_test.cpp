// The USB/IP server over loopback, driven by a USB/IP client written from the protocol
// document (what vhci-hcd does in a kernel): device list, import, then the GUD host pushes a
// frame through it and the simulated display shows it bit for bit; unlink on timeout; stall.
#include "sim/bridge/usbip_server.h"

#include <gtest/gtest.h>

#include <thread>

#include "driver/usb/gud_transport.h"
#include "sim/gud/gud_display.h"
#include "sim/usb/fault_injector.h"
#include "tests/testing/gud_fixtures.h"
#include "tests/testing/usbip_client.h"

namespace phosphor::sim::bridge {
namespace {

using Kind = usb::Fault::Kind;

class UsbipServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    gud_sim::GudDisplayConfig c;
    c.spec = testing::paper_800x480();
    c.lz4 = true;
    c.max_buffer_size = 100 * 120;
    gud = std::make_shared<gud_sim::GudUsbDevice>(c);
    faults = std::make_shared<usb::FaultInjector>(gud);
    server = std::make_unique<UsbipServer>(faults, UsbipServerOptions{"127.0.0.1", 0, "1-1"});
    ASSERT_TRUE(server->listen().ok());
    ASSERT_GT(server->port(), 0);
    thread = std::thread([this] { served = server->serve(); });
  }
  void TearDown() override {
    server->stop();
    thread.join();
    EXPECT_TRUE(served.ok()) << served.to_string();
  }
  std::unique_ptr<phosphor::usb::GudTransport> transport_over_usbip() {
    const int port = server->port();
    phosphor::usb::GudTransportOptions o;
    o.display = gud->display().config().spec;
    o.timeouts = {300, 300};
    o.scheme = "usbip";
    return std::make_unique<phosphor::usb::GudTransport>(
        [port, this](std::vector<std::unique_ptr<phosphor::usb::UsbLink>>& out) {
          std::unique_ptr<testing::UsbipLink> link;
          Status s = testing::UsbipLink::attach(port, "1-1", link);
          if (!s.ok()) return s;
          last_link = link.get();
          out.push_back(std::move(link));
          return Status::Ok();
        },
        o);
  }

  std::shared_ptr<gud_sim::GudUsbDevice> gud;
  std::shared_ptr<usb::FaultInjector> faults;
  std::unique_ptr<UsbipServer> server;
  std::thread thread;
  Status served;
  testing::UsbipLink* last_link = nullptr;
};

TEST_F(UsbipServerTest, DeviceListDescribesTheGudDisplay) {
  std::vector<testing::UsbipDeviceRecord> devices;
  ASSERT_TRUE(testing::usbip_devlist(server->port(), devices).ok());
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].busid, "1-1");
  EXPECT_EQ(devices[0].vendor, 0x1d50);
  EXPECT_EQ(devices[0].product, 0x614d);
  EXPECT_EQ(devices[0].speed, 3u);  // high speed
  EXPECT_EQ(devices[0].interface_classes, std::vector<uint8_t>{0xff});
}

TEST_F(UsbipServerTest, UnknownBusIdIsRefused) {
  std::unique_ptr<testing::UsbipLink> link;
  EXPECT_EQ(testing::UsbipLink::attach(server->port(), "3-7", link).code, ErrorCode::kNotFound);
}

TEST_F(UsbipServerTest, FrameThroughUsbipArrivesBitIdentical) {
  auto t = transport_over_usbip();
  const LevelFrame frame = testing::test_pattern(800, 480, 2, 77);
  const Status s = t->push(frame, {0, 0, 800, 480});
  ASSERT_TRUE(s.ok()) << s.to_string();
  std::lock_guard lock(server->device_mutex());
  EXPECT_EQ(gud->display().levels(), frame);
  EXPECT_EQ(gud->display().stats().set_buffers, 4u);
  EXPECT_GE(server->stats().submits, 10u);
}

TEST_F(UsbipServerTest, UnansweredTransferIsUnlinkedAndTheLinkRecovers) {
  auto t = transport_over_usbip();
  ASSERT_TRUE(t->connect().ok());
  {
    std::lock_guard lock(server->device_mutex());
    faults->add(usb::Fault::on_bulk(Kind::kNoResponse).times(2));
  }
  const LevelFrame frame = testing::test_pattern(800, 480, 2, 5);
  EXPECT_EQ(t->push(frame, {0, 0, 800, 480}).code, ErrorCode::kTimeout);
  ASSERT_NE(last_link, nullptr);
  EXPECT_EQ(last_link->unlinks_sent(), 2u);
  ASSERT_TRUE(t->push(frame, {}).ok());
  std::lock_guard lock(server->device_mutex());
  EXPECT_EQ(gud->display().levels(), frame);
  EXPECT_EQ(server->stats().unlinks, 2u);
}

TEST_F(UsbipServerTest, StallTravelsAsEpipeAndGetStatusNamesIt) {
  auto t = transport_over_usbip();
  ASSERT_TRUE(t->connect().ok());
  {
    std::lock_guard lock(server->device_mutex());
    gud->display().fail_next(gud::kReqSetBuffer, gud::kStatusBusy, 2);
  }
  const LevelFrame frame = testing::test_pattern(800, 480, 2, 5);
  const Status s = t->push(frame, {0, 0, 800, 480});
  EXPECT_EQ(s.code, ErrorCode::kBusy) << s.to_string();
}

TEST(UsbipServer, BusyPortIsANamedError) {
  gud_sim::GudDisplayConfig c;
  c.spec = testing::oled_128x64();
  auto dev = std::make_shared<gud_sim::GudUsbDevice>(c);
  UsbipServer a(dev, {"127.0.0.1", 0, "1-1"});
  ASSERT_TRUE(a.listen().ok());
  UsbipServer b(dev, {"127.0.0.1", a.port(), "1-1"});
  const Status s = b.listen();
  EXPECT_EQ(s.code, ErrorCode::kBusy);
  EXPECT_NE(s.detail.find("--port"), std::string::npos);
}

}  // namespace
}  // namespace phosphor::sim::bridge
