// UsbDevice: a simulated USB device as the bus sees it — descriptors, control transfers on
// endpoint 0, bulk and interrupt endpoints — independent of how it is attached. The same
// device object plugs into every bridge (in-process, umockdev usbdevfs, USB/IP), so the GUD
// display (sim/gud) and the HID display (sim/hid) are each written once.
//
// Threading: a bridge may call a device from its own worker thread; it serialises calls to
// one device, so a device needs no lock of its own for bridge calls. State a test reads from
// another thread must be guarded by the device.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace phosphor::sim::usb {

// USB 2.0 §9.3: the eight bytes of a SETUP packet, fields host-endian here.
struct SetupPacket {
  uint8_t request_type = 0;  // bmRequestType: bit7 direction, bits6-5 type, bits4-0 recipient
  uint8_t request = 0;       // bRequest
  uint16_t value = 0;        // wValue
  uint16_t index = 0;        // wIndex
  uint16_t length = 0;       // wLength

  bool device_to_host() const { return (request_type & 0x80) != 0; }
  int type() const { return (request_type >> 5) & 0x3; }  // 0 standard, 1 class, 2 vendor
  int recipient() const { return request_type & 0x1f; }   // 0 device, 1 interface, 2 endpoint

  // From/to the little-endian wire form.
  static SetupPacket parse(const uint8_t bytes[8]);
  void serialize(uint8_t bytes[8]) const;
};

inline constexpr int kRequestTypeStandard = 0;
inline constexpr int kRequestTypeClass = 1;
inline constexpr int kRequestTypeVendor = 2;

// How a transfer ends, as a bus reports it. A bridge turns each into what its host side
// sees (usbdevfs URB status, USB/IP status, a direct return).
enum class TransferStatus {
  kOk,            // completed; for IN, the reply may be shorter than asked (a short packet)
  kStall,         // the endpoint answered STALL
  kNoResponse,    // the device never answers (NAKs forever): the host's timeout fires
  kDisconnected,  // the device vanished during the transfer
};

const char* to_string(TransferStatus status);

struct ControlResult {
  TransferStatus status = TransferStatus::kOk;
  std::vector<uint8_t> data;  // IN: the reply (the bridge truncates to wLength); OUT: unused

  static ControlResult ok(std::vector<uint8_t> reply = {}) { return {TransferStatus::kOk, std::move(reply)}; }
  static ControlResult stall() { return {TransferStatus::kStall, {}}; }
};

struct BulkResult {
  TransferStatus status = TransferStatus::kOk;
  size_t actual = 0;          // OUT: bytes the device accepted (less than sent: a short transfer)
  std::vector<uint8_t> data;  // IN: bytes returned
};

// The descriptors a device answers standard GET_DESCRIPTOR with.
struct Descriptors {
  std::vector<uint8_t> device;         // 18-byte device descriptor
  std::vector<uint8_t> configuration;  // the whole configuration (config + interfaces + endpoints + class)
  std::vector<std::string> strings;    // string descriptor i+1 is strings[i] (ASCII); 0 is the language list

  uint16_t vendor_id() const;
  uint16_t product_id() const;
  uint16_t bcd_device() const;
  uint8_t device_class() const;
  uint8_t configuration_value() const;
  uint8_t interface_count() const;
};

// Builds descriptor bytes without hand-counting lengths.
class DescriptorBuilder {
 public:
  struct Endpoint {
    uint8_t address;        // bit7 = IN
    uint8_t attributes;     // 2 bulk, 3 interrupt
    uint16_t max_packet;
    uint8_t interval = 0;
  };
  struct Interface {
    uint8_t number = 0;
    uint8_t interface_class = 0xff;
    uint8_t subclass = 0;
    uint8_t protocol = 0;
    uint8_t string_index = 0;
    std::vector<uint8_t> class_descriptors;  // e.g. the HID descriptor, placed before endpoints
    std::vector<Endpoint> endpoints;
  };

  DescriptorBuilder(uint16_t vendor_id, uint16_t product_id, uint16_t bcd_device = 0x0100);
  DescriptorBuilder& usb_version(uint16_t bcd_usb);
  DescriptorBuilder& ep0_max_packet(uint8_t size);
  DescriptorBuilder& strings(std::string manufacturer, std::string product, std::string serial);
  DescriptorBuilder& add_interface(Interface interface);
  Descriptors build() const;

 private:
  uint16_t vendor_id_, product_id_, bcd_device_;
  uint16_t bcd_usb_ = 0x0200;
  uint8_t ep0_max_packet_ = 64;
  std::vector<std::string> strings_;
  std::vector<Interface> interfaces_;
};

// Link speed a bridge reports to the host (sysfs "speed", USB/IP speed field).
enum class Speed { kFull, kHigh };

class UsbDevice {
 public:
  virtual ~UsbDevice() = default;

  virtual const Descriptors& descriptors() const = 0;
  virtual Speed speed() const { return Speed::kHigh; }

  // Every control transfer on endpoint 0. The default handles the standard requests
  // (GET_DESCRIPTOR device/configuration/string, SET_CONFIGURATION, SET_INTERFACE,
  // GET_STATUS, CLEAR_FEATURE) and passes the rest to on_control().
  // `out` holds the host's data stage for OUT requests.
  virtual ControlResult control(const SetupPacket& setup, std::span<const uint8_t> out);

  // Host → device data on a bulk or interrupt OUT endpoint.
  virtual BulkResult transfer_out(uint8_t endpoint, std::span<const uint8_t> data);
  // Device → host data on a bulk or interrupt IN endpoint, at most `max_length` bytes.
  // kNoResponse means "nothing to send yet" (a NAK): the bridge holds the transfer and asks
  // again after poll_in_ready() says data may be there, or the host cancels it.
  virtual BulkResult transfer_in(uint8_t endpoint, size_t max_length);

  // The host reset the device or its configuration (USBDEVFS_RESET, SET_CONFIGURATION).
  virtual void on_reset() {}

 protected:
  // Class, vendor and unknown standard requests (e.g. HID's GET_DESCRIPTOR(Report) with
  // interface recipient). Default: stall.
  virtual ControlResult on_control(const SetupPacket& setup, std::span<const uint8_t> out);
};

// The standard-request part of UsbDevice::control(), for devices that override control().
// Returns false when `setup` is not a standard request it knows.
bool answer_standard_request(const Descriptors& descriptors, const SetupPacket& setup,
                             ControlResult& result);

// UTF-16LE string descriptor for `text` (ASCII), capped at the 255-byte descriptor limit.
std::vector<uint8_t> string_descriptor(const std::string& text);

}  // namespace phosphor::sim::usb
