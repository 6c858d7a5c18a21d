// The in-process bridge: a driver-side UsbLink that calls a simulated UsbDevice directly —
// no libusb, no kernel, no umockdev — for the fast unit tier and for `--to sim:PRESET`.
// Timeouts happen at once (a device that does not answer yields kTimeout without waiting).
#pragma once

#include <memory>
#include <mutex>

#include "driver/usb/usb_link.h"
#include "sim/usb/usb_device.h"

namespace phosphor::sim::bridge {

// One simulated bus slot: the device, and whether it is plugged in.
class InProcessBus {
 public:
  explicit InProcessBus(std::shared_ptr<usb::UsbDevice> device) : device_(std::move(device)) {}

  void unplug();
  void plug();  // re-plug: a new bus address, the device reset
  bool plugged() const;
  usb::UsbDevice& device() { return *device_; }

  // An opener for GudTransport: the device when plugged, nothing when not. The bus must
  // outlive the transports using the opener.
  phosphor::usb::LinkOpener opener();

 private:
  friend class InProcessLink;
  std::shared_ptr<usb::UsbDevice> device_;
  mutable std::mutex mutex_;
  bool plugged_ = true;
  int address_ = 2;
  uint64_t generation_ = 0;  // bumped on unplug: links of an older generation are dead
};

class InProcessLink : public phosphor::usb::UsbLink {
 public:
  // The bus must outlive the link (tests and the CLI own both).
  explicit InProcessLink(InProcessBus& bus);

  std::string describe() const override;
  const phosphor::usb::DeviceIdentity& identity() const override { return identity_; }
  std::vector<phosphor::usb::InterfaceInfo> interfaces() const override;
  Status claim(uint8_t interface) override;
  Status control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                    std::span<uint8_t> buffer, size_t& received, int timeout_ms) override;
  Status control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                     std::span<const uint8_t> data, int timeout_ms) override;
  Status bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent, int timeout_ms) override;

 private:
  Status alive() const;
  Status map(usb::TransferStatus status, const char* what);

  InProcessBus* bus_;
  uint64_t generation_;
  phosphor::usb::DeviceIdentity identity_;
};

// Parses a configuration descriptor (as sim devices hold it) into interface records.
std::vector<phosphor::usb::InterfaceInfo> parse_configuration(const std::vector<uint8_t>& config);

}  // namespace phosphor::sim::bridge
