#include "sim/usb/usb_device.h"

#include <algorithm>

namespace phosphor::sim::usb {

namespace {
constexpr uint8_t kGetStatus = 0x00;
constexpr uint8_t kClearFeature = 0x01;
constexpr uint8_t kSetFeature = 0x03;
constexpr uint8_t kGetDescriptor = 0x06;
constexpr uint8_t kGetConfiguration = 0x08;
constexpr uint8_t kSetConfiguration = 0x09;
constexpr uint8_t kGetInterface = 0x0a;
constexpr uint8_t kSetInterface = 0x0b;

constexpr uint8_t kDescriptorDevice = 1;
constexpr uint8_t kDescriptorConfiguration = 2;
constexpr uint8_t kDescriptorString = 3;

void put_le16(std::vector<uint8_t>& out, uint16_t v) {
  out.push_back(static_cast<uint8_t>(v & 0xff));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
uint16_t get_le16(const std::vector<uint8_t>& in, size_t at) {
  if (in.size() < at + 2) return 0;
  return static_cast<uint16_t>(in[at] | (in[at + 1] << 8));
}
}  // namespace

SetupPacket SetupPacket::parse(const uint8_t b[8]) {
  SetupPacket s;
  s.request_type = b[0];
  s.request = b[1];
  s.value = static_cast<uint16_t>(b[2] | (b[3] << 8));
  s.index = static_cast<uint16_t>(b[4] | (b[5] << 8));
  s.length = static_cast<uint16_t>(b[6] | (b[7] << 8));
  return s;
}

void SetupPacket::serialize(uint8_t b[8]) const {
  b[0] = request_type;
  b[1] = request;
  b[2] = static_cast<uint8_t>(value & 0xff);
  b[3] = static_cast<uint8_t>(value >> 8);
  b[4] = static_cast<uint8_t>(index & 0xff);
  b[5] = static_cast<uint8_t>(index >> 8);
  b[6] = static_cast<uint8_t>(length & 0xff);
  b[7] = static_cast<uint8_t>(length >> 8);
}

const char* to_string(TransferStatus status) {
  switch (status) {
    case TransferStatus::kOk: return "ok";
    case TransferStatus::kStall: return "stall";
    case TransferStatus::kNoResponse: return "no response";
    case TransferStatus::kDisconnected: return "disconnected";
  }
  return "?";
}

uint16_t Descriptors::vendor_id() const { return get_le16(device, 8); }
uint16_t Descriptors::product_id() const { return get_le16(device, 10); }
uint16_t Descriptors::bcd_device() const { return get_le16(device, 12); }
uint8_t Descriptors::device_class() const { return device.size() > 4 ? device[4] : 0; }
uint8_t Descriptors::configuration_value() const {
  return configuration.size() > 5 ? configuration[5] : 1;
}
uint8_t Descriptors::interface_count() const {
  return configuration.size() > 4 ? configuration[4] : 0;
}

DescriptorBuilder::DescriptorBuilder(uint16_t vendor_id, uint16_t product_id, uint16_t bcd_device)
    : vendor_id_(vendor_id), product_id_(product_id), bcd_device_(bcd_device) {}

DescriptorBuilder& DescriptorBuilder::usb_version(uint16_t bcd_usb) {
  bcd_usb_ = bcd_usb;
  return *this;
}
DescriptorBuilder& DescriptorBuilder::ep0_max_packet(uint8_t size) {
  ep0_max_packet_ = size;
  return *this;
}
DescriptorBuilder& DescriptorBuilder::strings(std::string manufacturer, std::string product,
                                              std::string serial) {
  strings_ = {std::move(manufacturer), std::move(product), std::move(serial)};
  return *this;
}
DescriptorBuilder& DescriptorBuilder::add_interface(Interface interface) {
  interfaces_.push_back(std::move(interface));
  return *this;
}

Descriptors DescriptorBuilder::build() const {
  Descriptors d;
  const bool have_strings = strings_.size() == 3;
  // The whole descriptor's room first: growing the vector by insert() trips GCC 12's
  // -Wstringop-overread false positive inside libstdc++'s reallocation at -O3.
  d.device.reserve(18);
  d.device = {18, kDescriptorDevice};
  put_le16(d.device, bcd_usb_);
  d.device.insert(d.device.end(), {0, 0, 0, ep0_max_packet_});
  put_le16(d.device, vendor_id_);
  put_le16(d.device, product_id_);
  put_le16(d.device, bcd_device_);
  d.device.push_back(have_strings && !strings_[0].empty() ? 1 : 0);
  d.device.push_back(have_strings && !strings_[1].empty() ? 2 : 0);
  d.device.push_back(have_strings && !strings_[2].empty() ? 3 : 0);
  d.device.push_back(1);  // bNumConfigurations

  std::vector<uint8_t>& c = d.configuration;
  c = {9, kDescriptorConfiguration, 0, 0, static_cast<uint8_t>(interfaces_.size()), 1, 0, 0x80, 50};
  for (const Interface& i : interfaces_) {
    c.insert(c.end(), {9, 4, i.number, 0, static_cast<uint8_t>(i.endpoints.size()),
                       i.interface_class, i.subclass, i.protocol, i.string_index});
    c.insert(c.end(), i.class_descriptors.begin(), i.class_descriptors.end());
    for (const Endpoint& e : i.endpoints) {
      c.insert(c.end(), {7, 5, e.address, e.attributes});
      put_le16(c, e.max_packet);
      c.push_back(e.interval);
    }
  }
  c[2] = static_cast<uint8_t>(c.size() & 0xff);
  c[3] = static_cast<uint8_t>(c.size() >> 8);
  if (have_strings) d.strings = strings_;
  return d;
}

std::vector<uint8_t> string_descriptor(const std::string& text) {
  const size_t chars = std::min<size_t>(text.size(), 126);  // 2 + 2·126 = 254 ≤ 255
  std::vector<uint8_t> out = {static_cast<uint8_t>(2 + 2 * chars), kDescriptorString};
  for (size_t i = 0; i < chars; ++i) {
    out.push_back(static_cast<uint8_t>(text[i]));
    out.push_back(0);
  }
  return out;
}

bool answer_standard_request(const Descriptors& descriptors, const SetupPacket& setup,
                             ControlResult& result) {
  if (setup.type() != kRequestTypeStandard) return false;
  result = ControlResult::ok();
  switch (setup.request) {
    case kGetDescriptor: {
      if (setup.recipient() != 0) return false;  // interface-level (HID report): the device's
      const uint8_t type = static_cast<uint8_t>(setup.value >> 8);
      const uint8_t index = static_cast<uint8_t>(setup.value & 0xff);
      if (type == kDescriptorDevice) {
        result.data = descriptors.device;
      } else if (type == kDescriptorConfiguration && index == 0) {
        result.data = descriptors.configuration;
      } else if (type == kDescriptorString && index == 0 && !descriptors.strings.empty()) {
        result.data = {4, kDescriptorString, 0x09, 0x04};  // en-US
      } else if (type == kDescriptorString && index >= 1 && index <= descriptors.strings.size()) {
        result.data = string_descriptor(descriptors.strings[index - 1]);
      } else {
        result = ControlResult::stall();
      }
      return true;
    }
    case kGetStatus:
      result.data = {0, 0};
      return true;
    case kGetConfiguration:
      result.data = {descriptors.configuration_value()};
      return true;
    case kGetInterface:
      result.data = {0};
      return true;
    case kSetConfiguration:
    case kSetInterface:
    case kClearFeature:
    case kSetFeature:
      return true;
    default:
      return false;
  }
}

ControlResult UsbDevice::control(const SetupPacket& setup, std::span<const uint8_t> out) {
  ControlResult result;
  if (answer_standard_request(descriptors(), setup, result)) {
    if (setup.request == kSetConfiguration) on_reset();
    return result;
  }
  return on_control(setup, out);
}

ControlResult UsbDevice::on_control(const SetupPacket&, std::span<const uint8_t>) {
  return ControlResult::stall();
}

BulkResult UsbDevice::transfer_out(uint8_t, std::span<const uint8_t>) {
  return {TransferStatus::kStall, 0, {}};
}

BulkResult UsbDevice::transfer_in(uint8_t, size_t) { return {TransferStatus::kStall, 0, {}}; }

}  // namespace phosphor::sim::usb
