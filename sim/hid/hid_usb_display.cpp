#include "sim/hid/hid_usb_display.h"

#include <cstring>

namespace phosphor::sim {
namespace {

using hid::protocol::ReportType;
using usb::TransferStatus;

constexpr uint8_t kInEndpoint = 0x81;
constexpr uint8_t kOutEndpoint = 0x02;

usb::ControlResult control_fault(HidUsbFault fault, std::vector<uint8_t> reply, size_t short_bytes) {
  switch (fault) {
    case HidUsbFault::kStall: return usb::ControlResult::stall();
    case HidUsbFault::kNoResponse: return {TransferStatus::kNoResponse, {}};
    case HidUsbFault::kDisconnect: return {TransferStatus::kDisconnected, {}};
    case HidUsbFault::kShort: reply.resize(std::min(reply.size(), short_bytes)); return usb::ControlResult::ok(reply);
    case HidUsbFault::kNone: break;
  }
  return usb::ControlResult::ok(std::move(reply));
}

}  // namespace

HidUsbDisplay::HidUsbDisplay(HidDisplayConfig config, HidUsbOptions options)
    : device_(std::move(config)), options_(options) {
  usb::DescriptorBuilder b(options_.vendor_id, options_.product_id, 0x0100);
  b.strings("phosphor", "simulated HID bitmapped display", "HID-0001");
  usb::DescriptorBuilder::Interface i;
  i.interface_class = hid::protocol::kInterfaceClassHid;
  hid::protocol::HidDescriptor hd;
  const size_t length = device_.report_descriptor().size();
  hd.wReportDescriptorLength = options_.declared_report_descriptor_length.value_or(static_cast<uint16_t>(length));
  const auto* raw = reinterpret_cast<const uint8_t*>(&hd);  // packed, little-endian host
  i.class_descriptors.assign(raw, raw + sizeof hd);
  i.endpoints.push_back({kInEndpoint, 3, 64, 1});
  if (options_.interrupt_out) i.endpoints.push_back({kOutEndpoint, 3, 64, 1});
  b.add_interface(i);
  descriptors_ = b.build();
}

HidUsbFault HidUsbDisplay::take_blit_fault() {
  if (faults_.blit == HidUsbFault::kNone) return HidUsbFault::kNone;
  if (faults_.blit_after > 0) {
    --faults_.blit_after;
    return HidUsbFault::kNone;
  }
  const HidUsbFault f = faults_.blit;
  faults_.blit = HidUsbFault::kNone;
  return f;
}

usb::BulkResult HidUsbDisplay::transfer_out(uint8_t endpoint, std::span<const uint8_t> data) {
  if (endpoint != kOutEndpoint || !options_.interrupt_out) return {TransferStatus::kStall, 0, {}};
  switch (take_blit_fault()) {
    case HidUsbFault::kStall: return {TransferStatus::kStall, 0, {}};
    case HidUsbFault::kNoResponse: return {TransferStatus::kNoResponse, 0, {}};
    case HidUsbFault::kDisconnect: return {TransferStatus::kDisconnected, 0, {}};
    case HidUsbFault::kShort: return {TransferStatus::kOk, std::min(data.size(), faults_.short_bytes), {}};
    case HidUsbFault::kNone: break;
  }
  if (!device_.output_report(data.data(), data.size())) return {TransferStatus::kStall, 0, {}};
  return {TransferStatus::kOk, data.size(), {}};
}

usb::BulkResult HidUsbDisplay::transfer_in(uint8_t endpoint, size_t) {
  if (endpoint != kInEndpoint) return {TransferStatus::kStall, 0, {}};
  return {TransferStatus::kNoResponse, 0, {}};  // no input to report: NAK
}

usb::ControlResult HidUsbDisplay::on_control(const usb::SetupPacket& s, std::span<const uint8_t> out) {
  const bool to_interface = s.recipient() == 1 && s.index == 0;
  if (s.type() == usb::kRequestTypeStandard && to_interface && s.device_to_host() &&
      s.request == 0x06 /* GET_DESCRIPTOR */ && (s.value >> 8) == hid::protocol::kDescriptorTypeReport) {
    return usb::ControlResult::ok(device_.report_descriptor());
  }
  if (s.type() != usb::kRequestTypeClass || !to_interface) return usb::ControlResult::stall();
  const auto type = static_cast<ReportType>(s.value >> 8);
  const auto id = static_cast<uint8_t>(s.value & 0xFF);
  switch (s.request) {
    case hid::protocol::kRequestGetReport: {
      if (!s.device_to_host()) return usb::ControlResult::stall();
      auto payload = device_.get_report(type, id);
      if (!payload) return usb::ControlResult::stall();
      std::vector<uint8_t> reply;
      reply.push_back(id);  // with report IDs, the data stage starts with the ID (HID 1.11 §7.2.1)
      reply.insert(reply.end(), payload->begin(), payload->end());
      if (type == ReportType::kFeature) {
        const HidUsbFault f = faults_.feature;
        faults_.feature = HidUsbFault::kNone;
        return control_fault(f, std::move(reply), faults_.short_bytes);
      }
      return usb::ControlResult::ok(std::move(reply));
    }
    case hid::protocol::kRequestSetReport: {
      if (s.device_to_host() || out.empty() || out[0] != id) return usb::ControlResult::stall();
      if (type == ReportType::kOutput) {
        const HidUsbFault f = take_blit_fault();
        if (f == HidUsbFault::kShort) return usb::ControlResult::stall();  // a control OUT is all or nothing
        if (f != HidUsbFault::kNone) return control_fault(f, {}, 0);
      }
      if (!device_.set_report(type, id, out.data() + 1, out.size() - 1)) return usb::ControlResult::stall();
      return usb::ControlResult::ok();
    }
    case hid::protocol::kRequestSetIdle: return usb::ControlResult::ok();
    default: return usb::ControlResult::stall();
  }
}

}  // namespace phosphor::sim
