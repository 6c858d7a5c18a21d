#include "sim/bridge/in_process_link.h"

#include <cstdio>

namespace phosphor::sim::bridge {

void InProcessBus::unplug() {
  std::lock_guard lock(mutex_);
  plugged_ = false;
  ++generation_;
}

void InProcessBus::plug() {
  std::lock_guard lock(mutex_);
  if (plugged_) return;
  plugged_ = true;
  ++address_;
  device_->on_reset();
}

bool InProcessBus::plugged() const {
  std::lock_guard lock(mutex_);
  return plugged_;
}

phosphor::usb::LinkOpener InProcessBus::opener() {
  return [this](std::vector<std::unique_ptr<phosphor::usb::UsbLink>>& out) -> Status {
    if (plugged()) out.push_back(std::make_unique<InProcessLink>(*this));
    return Status::Ok();
  };
}

std::vector<phosphor::usb::InterfaceInfo> parse_configuration(const std::vector<uint8_t>& c) {
  std::vector<phosphor::usb::InterfaceInfo> out;
  size_t at = 0;
  while (at + 2 <= c.size()) {
    const size_t len = c[at];
    if (len < 2 || at + len > c.size()) break;
    if (c[at + 1] == 4 && len >= 9) {
      phosphor::usb::InterfaceInfo i;
      i.number = c[at + 2];
      i.interface_class = c[at + 5];
      out.push_back(i);
    } else if (c[at + 1] == 5 && len >= 7 && !out.empty()) {
      out.back().endpoints.push_back({c[at + 2], c[at + 3], static_cast<uint16_t>(c[at + 4] | (c[at + 5] << 8))});
    }
    at += len;
  }
  return out;
}

InProcessLink::InProcessLink(InProcessBus& bus) : bus_(&bus) {
  std::lock_guard lock(bus_->mutex_);
  generation_ = bus_->generation_;
  const usb::Descriptors& d = bus_->device_->descriptors();
  identity_.vendor_id = d.vendor_id();
  identity_.product_id = d.product_id();
  identity_.bus = 1;
  identity_.address = bus_->address_;
  if (d.strings.size() == 3) {
    identity_.manufacturer = d.strings[0];
    identity_.product = d.strings[1];
    identity_.serial = d.strings[2];
  }
}

std::string InProcessLink::describe() const {
  char b[64];
  std::snprintf(b, sizeof b, "in-process %03d:%03d %04x:%04x", identity_.bus, identity_.address,
                identity_.vendor_id, identity_.product_id);
  return b;
}

std::vector<phosphor::usb::InterfaceInfo> InProcessLink::interfaces() const {
  return parse_configuration(bus_->device_->descriptors().configuration);
}

Status InProcessLink::alive() const {
  if (!bus_->plugged_ || bus_->generation_ != generation_) {
    return {ErrorCode::kNoDevice, describe() + " is unplugged"};
  }
  return Status::Ok();
}

Status InProcessLink::map(usb::TransferStatus status, const char* what) {
  switch (status) {
    case usb::TransferStatus::kOk: return Status::Ok();
    case usb::TransferStatus::kStall: return {ErrorCode::kPipe, std::string(what) + " to " + describe() + " stalled"};
    case usb::TransferStatus::kNoResponse:
      return {ErrorCode::kTimeout, std::string(what) + " to " + describe() + " got no answer"};
    case usb::TransferStatus::kDisconnected:
      bus_->plugged_ = false;
      ++bus_->generation_;
      return {ErrorCode::kNoDevice, std::string(what) + ": " + describe() + " vanished"};
  }
  return {ErrorCode::kInternal, "unknown transfer status"};
}

Status InProcessLink::claim(uint8_t) {
  std::lock_guard lock(bus_->mutex_);
  return alive();
}

Status InProcessLink::control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                                 std::span<uint8_t> buffer, size_t& received, int) {
  std::lock_guard lock(bus_->mutex_);
  received = 0;
  if (Status s = alive(); !s.ok()) return s;
  const usb::SetupPacket setup{request_type, request, value, index,
                               static_cast<uint16_t>(std::min<size_t>(buffer.size(), 0xffff))};
  usb::ControlResult r = bus_->device_->control(setup, {});
  if (Status s = map(r.status, "control IN"); !s.ok()) return s;
  // The data stage carries at most wLength bytes, whatever the device wanted to say.
  received = std::min<size_t>(r.data.size(), setup.length);
  std::copy(r.data.begin(), r.data.begin() + static_cast<long>(received), buffer.begin());
  return Status::Ok();
}

Status InProcessLink::control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                                  std::span<const uint8_t> data, int) {
  std::lock_guard lock(bus_->mutex_);
  if (Status s = alive(); !s.ok()) return s;
  const usb::SetupPacket setup{request_type, request, value, index, static_cast<uint16_t>(data.size())};
  return map(bus_->device_->control(setup, data).status, "control OUT");
}

Status InProcessLink::bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent, int) {
  std::lock_guard lock(bus_->mutex_);
  sent = 0;
  if (Status s = alive(); !s.ok()) return s;
  usb::BulkResult r = bus_->device_->transfer_out(endpoint, data);
  if (Status s = map(r.status, "bulk OUT"); !s.ok()) return s;
  sent = std::min(r.actual, data.size());
  return Status::Ok();
}

}  // namespace phosphor::sim::bridge
