// LibusbLink: UsbLink over libusb (real devices; simulated ones through umockdev), plus the
// device discovery behind `phosphor list devices` and `--to usb[:VID:PID]`.
#pragma once

#include <optional>
#include <vector>

#include "driver/protocol/gud.h"
#include "driver/usb/usb_link.h"

struct libusb_context;
struct libusb_device_handle;

namespace phosphor::usb {

// One libusb context; links keep it alive.
class LibusbContext {
 public:
  static Status create(std::shared_ptr<LibusbContext>& out);
  ~LibusbContext();
  libusb_context* get() const { return ctx_; }

 private:
  libusb_context* ctx_ = nullptr;
};

class LibusbLink : public UsbLink {
 public:
  LibusbLink(std::shared_ptr<LibusbContext> ctx, libusb_device_handle* handle, DeviceIdentity identity,
             std::vector<InterfaceInfo> interfaces);
  ~LibusbLink() override;

  std::string describe() const override;
  const DeviceIdentity& identity() const override { return identity_; }
  std::vector<InterfaceInfo> interfaces() const override { return interfaces_; }
  Status claim(uint8_t interface) override;
  Status control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                    std::span<uint8_t> buffer, size_t& received, int timeout_ms) override;
  Status control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                     std::span<const uint8_t> data, int timeout_ms) override;
  Status bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent, int timeout_ms) override;

 private:
  std::shared_ptr<LibusbContext> ctx_;
  libusb_device_handle* handle_;
  DeviceIdentity identity_;
  std::vector<InterfaceInfo> interfaces_;
  std::vector<int> claimed_;
};

// A device on the bus as `phosphor list devices` shows it.
struct UsbDeviceListing {
  DeviceIdentity identity;
  std::vector<InterfaceInfo> interfaces;
  bool has_vendor_interface = false;
  bool known_gud_id = false;  // VID:PID in gud::kDefaultIds
  std::string open_error;     // why it could not be opened for strings, if it could not
};

Status list_usb_devices(std::vector<UsbDeviceListing>& out);

// Opens every device whose VID:PID is in `ids` (empty: every device with a vendor-class
// interface), each in a fresh libusb context so a re-plugged device is seen again.
LinkOpener libusb_opener(std::vector<gud::UsbId> ids);

// "1d50:614d" → UsbId; nullopt when malformed.
std::optional<gud::UsbId> parse_usb_id(const std::string& text);

}  // namespace phosphor::usb
