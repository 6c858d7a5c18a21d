// UsbLink: the few USB operations the GUD host needs from one opened device — its
// interfaces, claiming one, control transfers and bulk OUT — each returning a Status with
// a named error. Backends: LibusbLink (driver/usb/libusb_link.h, real devices and umockdev)
// and sim/bridge's in-process link to a simulated device (unit tier, no libusb).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "driver/error.h"

namespace phosphor::usb {

struct EndpointInfo {
  uint8_t address = 0;     // bit 7: IN
  uint8_t attributes = 0;  // bits 1..0: 2 bulk, 3 interrupt
  uint16_t max_packet = 0;
  bool is_bulk_out() const { return (address & 0x80) == 0 && (attributes & 3) == 2; }
};

struct InterfaceInfo {
  uint8_t number = 0;
  uint8_t interface_class = 0;
  std::vector<EndpointInfo> endpoints;
};

struct DeviceIdentity {
  uint16_t vendor_id = 0, product_id = 0;
  int bus = 0, address = 0;
  std::string manufacturer, product, serial;
};

class UsbLink {
 public:
  virtual ~UsbLink() = default;

  // "usb 001:002 1d50:614d" — for errors and `name()`.
  virtual std::string describe() const = 0;
  virtual const DeviceIdentity& identity() const = 0;
  virtual std::vector<InterfaceInfo> interfaces() const = 0;
  // Claims the interface, detaching a kernel driver bound to it where the system allows.
  virtual Status claim(uint8_t interface) = 0;

  // Control IN of up to `buffer.size()` bytes; `received` is what the device sent.
  virtual Status control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                            std::span<uint8_t> buffer, size_t& received, int timeout_ms) = 0;
  virtual Status control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                             std::span<const uint8_t> data, int timeout_ms) = 0;
  // One bulk OUT transfer; `sent` is what the device accepted (short when < data.size()).
  virtual Status bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent,
                          int timeout_ms) = 0;
};

// Finds the devices a transport may use, opened: called at first connect and again after
// an unplug, so a re-plugged display (new bus address) is found again.
using LinkOpener = std::function<Status(std::vector<std::unique_ptr<UsbLink>>& candidates)>;

}  // namespace phosphor::usb
