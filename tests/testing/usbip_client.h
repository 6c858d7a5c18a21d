// A minimal USB/IP client — the host side vhci-hcd implements in the kernel — written from
// the protocol document so the USB/IP server can be tested over loopback on machines
// without vhci-hcd. UsbipLink lets the GUD host (GudTransport) drive a display through it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "driver/usb/usb_link.h"

namespace phosphor::testing {

struct UsbipDeviceRecord {
  std::string path, busid;
  uint32_t busnum = 0, devnum = 0, speed = 0;
  uint16_t vendor = 0, product = 0, bcd_device = 0;
  uint8_t num_interfaces = 0;
  std::vector<uint8_t> interface_classes;  // from OP_REP_DEVLIST
};

// OP_REQ_DEVLIST on a fresh connection.
Status usbip_devlist(int port, std::vector<UsbipDeviceRecord>& out);

class UsbipLink : public usb::UsbLink {
 public:
  ~UsbipLink() override;
  // Connects to 127.0.0.1:port and imports `busid`; then reads the descriptors over EP0.
  static Status attach(int port, const std::string& busid, std::unique_ptr<UsbipLink>& out);

  std::string describe() const override { return "usbip 127.0.0.1 " + busid_; }
  const usb::DeviceIdentity& identity() const override { return identity_; }
  std::vector<usb::InterfaceInfo> interfaces() const override { return interfaces_; }
  Status claim(uint8_t) override { return Status::Ok(); }
  Status control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                    std::span<uint8_t> buffer, size_t& received, int timeout_ms) override;
  Status control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                     std::span<const uint8_t> data, int timeout_ms) override;
  Status bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent, int timeout_ms) override;

  const UsbipDeviceRecord& record() const { return record_; }
  // Sends CMD_SUBMIT and waits up to timeout_ms for RET_SUBMIT; on timeout sends CMD_UNLINK
  // (as vhci-hcd does when a URB is cancelled) and returns kTimeout.
  Status submit(uint32_t direction, uint8_t endpoint, const uint8_t setup[8], std::span<const uint8_t> out,
                size_t in_length, std::vector<uint8_t>& in, size_t& actual, int timeout_ms);
  uint64_t unlinks_sent() const { return unlinks_; }

 private:
  int fd_ = -1;
  uint32_t seq_ = 0;
  uint64_t unlinks_ = 0;
  std::string busid_;
  UsbipDeviceRecord record_;
  usb::DeviceIdentity identity_;
  std::vector<usb::InterfaceInfo> interfaces_;
};

}  // namespace phosphor::testing
