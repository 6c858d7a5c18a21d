// The umockdev bridge drives the real libusb: enumeration through udev/sysfs, open, claim,
// control IN/OUT, stall, timeout (cancel), bulk and interrupt endpoints, short transfers,
// kernel-driver detach and hot-unplug, against a small simulated device.
#include "sim/bridge/umockdev_bridge.h"

#include <gtest/gtest.h>
#include <libusb.h>

#include <fcntl.h>
#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <thread>

namespace phosphor::sim {
namespace {

// A vendor-class device with one bulk OUT, one bulk IN and one interrupt IN endpoint.
// Vendor requests: 0x01 IN reads the stored bytes, 0x02 OUT stores bytes, 0x03 stalls,
// 0x04 never answers. Bulk OUT accepts at most `accept_limit` bytes per transfer.
class LoopbackDevice : public usb::UsbDevice {
 public:
  LoopbackDevice() {
    usb::DescriptorBuilder b(0x1209, 0x0001, 0x0102);
    b.strings("phosphor", "loopback", "L-0001");
    usb::DescriptorBuilder::Interface i;
    i.endpoints = {{0x01, 2, 512}, {0x81, 2, 512}, {0x82, 3, 64, 1}};
    b.add_interface(i);
    descriptors_ = b.build();
  }
  const usb::Descriptors& descriptors() const override { return descriptors_; }

  usb::BulkResult transfer_out(uint8_t endpoint, std::span<const uint8_t> data) override {
    if (endpoint != 0x01) return {usb::TransferStatus::kStall, 0, {}};
    const size_t n = std::min(data.size(), accept_limit);
    received.insert(received.end(), data.begin(), data.begin() + static_cast<long>(n));
    return {usb::TransferStatus::kOk, n, {}};
  }
  usb::BulkResult transfer_in(uint8_t endpoint, size_t max_length) override {
    if (endpoint == 0x81) {
      std::vector<uint8_t> out(received.begin(),
                               received.begin() + static_cast<long>(std::min(max_length, received.size())));
      return {usb::TransferStatus::kOk, out.size(), out};
    }
    if (endpoint == 0x82) {
      if (reports.empty()) return {usb::TransferStatus::kNoResponse, 0, {}};  // NAK
      std::vector<uint8_t> r = reports.front();
      reports.pop_front();
      return {usb::TransferStatus::kOk, r.size(), r};
    }
    return {usb::TransferStatus::kStall, 0, {}};
  }

  std::vector<uint8_t> stored;
  std::vector<uint8_t> received;
  std::deque<std::vector<uint8_t>> reports;
  size_t accept_limit = SIZE_MAX;

 protected:
  usb::ControlResult on_control(const usb::SetupPacket& s, std::span<const uint8_t> out) override {
    if (s.type() != usb::kRequestTypeVendor) return usb::ControlResult::stall();
    switch (s.request) {
      case 0x01: return usb::ControlResult::ok(stored);
      case 0x02: stored.assign(out.begin(), out.end()); return usb::ControlResult::ok();
      case 0x04: return {usb::TransferStatus::kNoResponse, {}};
      default: return usb::ControlResult::stall();
    }
  }

 private:
  usb::Descriptors descriptors_;
};

class UmockdevBridgeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    device = std::make_shared<LoopbackDevice>();
    node = bridge.plug(device, options);
    ASSERT_EQ(libusb_init(&ctx), 0);
  }
  void TearDown() override {
    if (handle) libusb_close(handle);
    libusb_exit(ctx);
  }
  void open() {
    handle = libusb_open_device_with_vid_pid(ctx, 0x1209, 0x0001);
    ASSERT_NE(handle, nullptr);
    ASSERT_EQ(libusb_claim_interface(handle, 0), 0);
  }

  bridge::UmockdevBridge bridge;
  bridge::PlugOptions options;
  std::shared_ptr<LoopbackDevice> device;
  std::string node;
  libusb_context* ctx = nullptr;
  libusb_device_handle* handle = nullptr;
};

TEST_F(UmockdevBridgeTest, LibusbEnumeratesTheSimulatedDevice) {
  EXPECT_EQ(node, "/dev/bus/usb/001/002");
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  ASSERT_EQ(n, 1);
  libusb_device_descriptor dd{};
  ASSERT_EQ(libusb_get_device_descriptor(list[0], &dd), 0);
  EXPECT_EQ(dd.idVendor, 0x1209);
  EXPECT_EQ(dd.idProduct, 0x0001);
  EXPECT_EQ(dd.bcdDevice, 0x0102);
  EXPECT_EQ(libusb_get_bus_number(list[0]), 1);
  EXPECT_EQ(libusb_get_device_address(list[0]), 2);
  libusb_config_descriptor* config = nullptr;
  ASSERT_EQ(libusb_get_active_config_descriptor(list[0], &config), 0);
  ASSERT_EQ(config->bNumInterfaces, 1);
  const libusb_interface_descriptor& alt = config->interface[0].altsetting[0];
  EXPECT_EQ(alt.bInterfaceClass, 0xff);
  ASSERT_EQ(alt.bNumEndpoints, 3);
  EXPECT_EQ(alt.endpoint[0].bEndpointAddress, 0x01);
  EXPECT_EQ(alt.endpoint[2].bmAttributes & 3, LIBUSB_TRANSFER_TYPE_INTERRUPT);
  libusb_free_config_descriptor(config);
  libusb_free_device_list(list, 1);
}

TEST_F(UmockdevBridgeTest, StringDescriptorsComeThroughControlTransfers) {
  open();
  unsigned char text[64] = {};
  ASSERT_GT(libusb_get_string_descriptor_ascii(handle, 2, text, sizeof text), 0);
  EXPECT_STREQ(reinterpret_cast<char*>(text), "loopback");
  ASSERT_GT(libusb_get_string_descriptor_ascii(handle, 3, text, sizeof text), 0);
  EXPECT_STREQ(reinterpret_cast<char*>(text), "L-0001");
}

TEST_F(UmockdevBridgeTest, ControlOutThenInRoundTrips) {
  open();
  unsigned char out[5] = {1, 2, 3, 4, 5};
  EXPECT_EQ(libusb_control_transfer(handle, 0x41, 0x02, 0, 0, out, 5, 1000), 5);
  unsigned char in[16] = {};
  EXPECT_EQ(libusb_control_transfer(handle, 0xc1, 0x01, 0, 0, in, 16, 1000), 5);
  EXPECT_EQ(std::memcmp(in, out, 5), 0);
  // The reply is cut to wLength, as a real device's data stage is.
  EXPECT_EQ(libusb_control_transfer(handle, 0xc1, 0x01, 0, 0, in, 3, 1000), 3);
}

TEST_F(UmockdevBridgeTest, StallBecomesPipeError) {
  open();
  unsigned char in[4];
  EXPECT_EQ(libusb_control_transfer(handle, 0xc1, 0x03, 0, 0, in, 4, 1000), LIBUSB_ERROR_PIPE);
}

TEST_F(UmockdevBridgeTest, SilentDeviceTimesOutAndTheUrbIsDiscarded) {
  open();
  unsigned char in[4];
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(libusb_control_transfer(handle, 0xc1, 0x04, 0, 0, in, 4, 50), LIBUSB_ERROR_TIMEOUT);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_EQ(bridge.counters(node).discarded, 1u);
  // The device is still usable afterwards.
  EXPECT_EQ(libusb_control_transfer(handle, 0xc1, 0x01, 0, 0, in, 4, 1000), 0);
}

TEST_F(UmockdevBridgeTest, BulkOutArrivesAndBulkInReturnsIt) {
  open();
  std::vector<unsigned char> data(100000);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<unsigned char>(i * 7);
  int sent = 0;
  ASSERT_EQ(libusb_bulk_transfer(handle, 0x01, data.data(), static_cast<int>(data.size()), &sent, 1000), 0);
  EXPECT_EQ(sent, 100000);
  {
    std::lock_guard lock(bridge.device_mutex());
    EXPECT_EQ(device->received, std::vector<uint8_t>(data.begin(), data.end()));
  }
  std::vector<unsigned char> back(64);
  int got = 0;
  ASSERT_EQ(libusb_bulk_transfer(handle, 0x81, back.data(), 64, &got, 1000), 0);
  EXPECT_EQ(got, 64);
  EXPECT_EQ(std::memcmp(back.data(), data.data(), 64), 0);
}

TEST_F(UmockdevBridgeTest, ShortBulkOutIsReported) {
  open();
  {
    std::lock_guard lock(bridge.device_mutex());
    device->accept_limit = 10;
  }
  unsigned char data[64] = {};
  int sent = 0;
  ASSERT_EQ(libusb_bulk_transfer(handle, 0x01, data, 64, &sent, 1000), 0);
  EXPECT_EQ(sent, 10);
}

TEST_F(UmockdevBridgeTest, InterruptInWaitsForData) {
  open();
  unsigned char in[8];
  int got = -1;
  EXPECT_EQ(libusb_interrupt_transfer(handle, 0x82, in, 8, &got, 30), LIBUSB_ERROR_TIMEOUT);
  {
    std::lock_guard lock(bridge.device_mutex());
    device->reports.push_back({0xaa, 0xbb});
  }
  ASSERT_EQ(libusb_interrupt_transfer(handle, 0x82, in, 8, &got, 1000), 0);
  EXPECT_EQ(got, 2);
  EXPECT_EQ(in[1], 0xbb);
}

TEST_F(UmockdevBridgeTest, UnplugFailsTransfersWithNoDevice) {
  open();
  bridge.unplug(node);
  EXPECT_FALSE(bridge.plugged(node));
  unsigned char in[4];
  EXPECT_EQ(libusb_control_transfer(handle, 0xc1, 0x01, 0, 0, in, 4, 200), LIBUSB_ERROR_NO_DEVICE);
  int sent = 0;
  EXPECT_EQ(libusb_bulk_transfer(handle, 0x01, in, 4, &sent, 200), LIBUSB_ERROR_NO_DEVICE);
}

TEST_F(UmockdevBridgeTest, UnplugDuringAPendingTransferEndsIt) {
  open();
  // A held interrupt IN is in flight when the device goes away.
  libusb_transfer* t = libusb_alloc_transfer(0);
  unsigned char in[8];
  int done = 0;
  libusb_fill_interrupt_transfer(
      t, handle, 0x82, in, 8, [](libusb_transfer* x) { *static_cast<int*>(x->user_data) = 1 + x->status; },
      &done, 5000);
  ASSERT_EQ(libusb_submit_transfer(t), 0);
  timeval tv{0, 20000};
  libusb_handle_events_timeout(ctx, &tv);
  bridge.unplug(node);
  const auto start = std::chrono::steady_clock::now();
  while (!done && std::chrono::steady_clock::now() - start < std::chrono::seconds(2)) {
    libusb_handle_events_timeout(ctx, &tv);
  }
  EXPECT_EQ(done, 1 + LIBUSB_TRANSFER_NO_DEVICE);
  libusb_free_transfer(t);
}

// usbdevfs keeps URBs per open file: two handles on one device each reap only what they
// submitted, whatever the order, and closing one cancels its pending URBs without
// touching the other's. Raw ioctls, so the order is exactly the test's.
// A control URB for request `request` with `length` bytes of data after the SETUP packet
// in `buffer` (which must hold 8 + length bytes).
usbdevfs_urb control_urb(unsigned char* buffer, uint8_t request_type, uint8_t request, uint16_t length) {
  std::memset(buffer, 0, 8 + length);
  buffer[0] = request_type;
  buffer[1] = request;
  buffer[6] = static_cast<unsigned char>(length & 0xff);
  buffer[7] = static_cast<unsigned char>(length >> 8);
  usbdevfs_urb urb{};
  urb.type = USBDEVFS_URB_TYPE_CONTROL;
  urb.endpoint = 0;
  urb.buffer = buffer;
  urb.buffer_length = 8 + length;
  return urb;
}

usbdevfs_urb* reap(int fd) {
  void* urb = nullptr;
  return ::ioctl(fd, USBDEVFS_REAPURBNDELAY, &urb) == 0 ? static_cast<usbdevfs_urb*>(urb) : nullptr;
}

TEST_F(UmockdevBridgeTest, EachOpenFileReapsOnlyItsOwnUrbs) {
  {
    std::lock_guard lock(bridge.device_mutex());
    device->stored = {0xA1, 0xA2, 0xA3};
  }
  const int a = ::open(node.c_str(), O_RDWR), b = ::open(node.c_str(), O_RDWR);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  unsigned char a_buffer[8 + 16], b_buffer[8 + 16], silent_buffer[8 + 4];
  usbdevfs_urb read_on_a = control_urb(a_buffer, 0xc1, 0x01, 16);
  unsigned char bulk[4] = {0xB1, 0xB2, 0xB3, 0xB4};
  usbdevfs_urb write_on_b{};
  write_on_b.type = USBDEVFS_URB_TYPE_BULK;
  write_on_b.endpoint = 0x01;
  write_on_b.buffer = bulk;
  write_on_b.buffer_length = sizeof bulk;
  usbdevfs_urb read_on_b = control_urb(b_buffer, 0xc1, 0x01, 16);

  // a submits first, then b twice; b reaps first and must get its own two, in order.
  ASSERT_EQ(::ioctl(a, USBDEVFS_SUBMITURB, &read_on_a), 0);
  ASSERT_EQ(::ioctl(b, USBDEVFS_SUBMITURB, &write_on_b), 0);
  ASSERT_EQ(::ioctl(b, USBDEVFS_SUBMITURB, &read_on_b), 0);
  usbdevfs_urb* got = reap(b);
  ASSERT_EQ(got, &write_on_b);
  EXPECT_EQ(got->status, 0);
  EXPECT_EQ(got->actual_length, 4);
  got = reap(b);
  ASSERT_EQ(got, &read_on_b);
  EXPECT_EQ(got->actual_length, 3);
  EXPECT_EQ(b_buffer[8], 0xA1);
  void* none = nullptr;
  EXPECT_EQ(::ioctl(b, USBDEVFS_REAPURBNDELAY, &none), -1);
  EXPECT_EQ(errno, EAGAIN);  // a's URB is not b's to reap
  got = reap(a);
  ASSERT_EQ(got, &read_on_a);
  EXPECT_EQ(got->actual_length, 3);
  EXPECT_EQ(std::memcmp(a_buffer + 8, "\xA1\xA2\xA3", 3), 0);

  // A URB the device never answers, left pending on a when a closes: the bridge cancels
  // it, and b neither reaps it nor can discard it.
  usbdevfs_urb silent = control_urb(silent_buffer, 0xc1, 0x04, 4);
  ASSERT_EQ(::ioctl(a, USBDEVFS_SUBMITURB, &silent), 0);
  EXPECT_EQ(::ioctl(b, USBDEVFS_DISCARDURB, &silent), -1);
  EXPECT_EQ(errno, EINVAL);
  ::close(a);
  // umockdev notices the closed socket on its own thread.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (bridge.counters(node).discarded == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(bridge.counters(node).discarded, 1u);
  EXPECT_EQ(::ioctl(b, USBDEVFS_REAPURBNDELAY, &none), -1);
  EXPECT_EQ(errno, EAGAIN);
  ::close(b);
}

// Two libusb handles on one device, their asynchronous transfers in flight together:
// each completes on its own handle with its own data.
TEST_F(UmockdevBridgeTest, TwoLibusbHandlesInterleaveTransfers) {
  open();
  libusb_device_handle* second = libusb_open_device_with_vid_pid(ctx, 0x1209, 0x0001);
  ASSERT_NE(second, nullptr);
  struct Done {
    int completed = 0;
    libusb_device_handle* on = nullptr;
    libusb_transfer_status status = LIBUSB_TRANSFER_ERROR;
    int actual = -1;
  };
  auto callback = [](libusb_transfer* t) {
    auto* d = static_cast<Done*>(t->user_data);
    d->completed = 1;
    d->on = t->dev_handle;
    d->status = t->status;
    d->actual = t->actual_length;
  };
  std::vector<unsigned char> out(3000, 0x5A);
  unsigned char control[8 + 8] = {};
  libusb_fill_control_setup(control, 0xc1, 0x01, 0, 0, 8);
  Done bulk_done, control_done;
  libusb_transfer* bulk = libusb_alloc_transfer(0);
  libusb_transfer* ctrl = libusb_alloc_transfer(0);
  libusb_fill_bulk_transfer(bulk, handle, 0x01, out.data(), static_cast<int>(out.size()), callback, &bulk_done, 1000);
  libusb_fill_control_transfer(ctrl, second, control, callback, &control_done, 1000);
  {
    std::lock_guard lock(bridge.device_mutex());
    device->stored = {1, 2, 3, 4, 5, 6};
  }
  ASSERT_EQ(libusb_submit_transfer(bulk), 0);
  ASSERT_EQ(libusb_submit_transfer(ctrl), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!(bulk_done.completed && control_done.completed) && std::chrono::steady_clock::now() < deadline) {
    timeval tv{0, 100000};
    libusb_handle_events_timeout_completed(ctx, &tv, nullptr);
  }
  EXPECT_EQ(bulk_done.on, handle);
  EXPECT_EQ(bulk_done.status, LIBUSB_TRANSFER_COMPLETED);
  EXPECT_EQ(bulk_done.actual, 3000);
  EXPECT_EQ(control_done.on, second);
  EXPECT_EQ(control_done.status, LIBUSB_TRANSFER_COMPLETED);
  EXPECT_EQ(control_done.actual, 6);
  EXPECT_EQ(std::memcmp(libusb_control_transfer_get_data(ctrl), "\x01\x02\x03\x04\x05\x06", 6), 0);
  libusb_free_transfer(bulk);
  libusb_free_transfer(ctrl);
  libusb_close(second);
  std::lock_guard lock(bridge.device_mutex());
  EXPECT_EQ(device->received.size(), 3000u);
}

TEST(UmockdevBridgeKernelDriver, LibusbDetachesABoundKernelDriver) {
  bridge::UmockdevBridge bridge;
  auto device = std::make_shared<LoopbackDevice>();
  const std::string node = bridge.plug(device, {.bus = 3, .devnum = 7, .kernel_driver = "gud"});
  EXPECT_EQ(node, "/dev/bus/usb/003/007");
  libusb_context* ctx = nullptr;
  ASSERT_EQ(libusb_init(&ctx), 0);
  libusb_device_handle* h = libusb_open_device_with_vid_pid(ctx, 0x1209, 0x0001);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(libusb_kernel_driver_active(h, 0), 1);
  EXPECT_EQ(libusb_claim_interface(h, 0), LIBUSB_ERROR_BUSY);
  ASSERT_EQ(libusb_set_auto_detach_kernel_driver(h, 1), 0);
  EXPECT_EQ(libusb_claim_interface(h, 0), 0);
  EXPECT_EQ(bridge.kernel_driver(node), "");
  EXPECT_EQ(libusb_kernel_driver_active(h, 0), 0);
  libusb_close(h);
  libusb_exit(ctx);
}

TEST(UmockdevBridgePreload, IsActiveUnderTheLauncher) {
  EXPECT_TRUE(bridge::UmockdevBridge::preload_active());
}

}  // namespace
}  // namespace phosphor::sim
