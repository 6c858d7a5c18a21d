// HidUsbDisplay: the simulated HID bitmapped display (sim/hid/hid_display_device.h) as a
// USB device (sim/usb), so any bridge can attach it: one HID interface (class 3) with its
// HID class descriptor, an interrupt IN endpoint (0x81) and, unless configured away, an
// interrupt OUT endpoint (0x02) for output reports. It answers GET_DESCRIPTOR(Report),
// GET_REPORT, SET_REPORT and SET_IDLE on endpoint 0.
//
// Fault injection for the driver's fault tests: each fault fires once, on the transfer
// it names, and the device is healthy afterwards (a device that stalls one report, say
// while busy). Set faults while holding the bridge's device mutex.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "sim/hid/hid_display_device.h"
#include "sim/usb/usb_device.h"

namespace phosphor::sim {

enum class HidUsbFault {
  kNone,
  kStall,       // the endpoint answers STALL
  kNoResponse,  // the device never answers: the host times out
  kDisconnect,  // the device vanishes during the transfer
  kShort,       // OUT: the device takes only `short_bytes`; IN: it returns only `short_bytes`
};

struct HidUsbFaults {
  HidUsbFault blit = HidUsbFault::kNone;  // on an output report (interrupt OUT or SET_REPORT)
  int blit_after = 0;                     // healthy output reports before the fault fires
  HidUsbFault feature = HidUsbFault::kNone;  // on GET_REPORT(Feature)
  size_t short_bytes = 1;
};

struct HidUsbOptions {
  uint16_t vendor_id = 0x1209;  // pid.codes test VID
  uint16_t product_id = 0x0005;
  bool interrupt_out = true;  // false: output reports go by SET_REPORT(Output) on endpoint 0
  // The report descriptor length the HID class descriptor declares (a hostile device may
  // declare more than it has, or more than any host accepts); default: the true length.
  std::optional<uint16_t> declared_report_descriptor_length;
};

class HidUsbDisplay : public usb::UsbDevice {
 public:
  HidUsbDisplay(HidDisplayConfig config, HidUsbOptions options = {});

  const usb::Descriptors& descriptors() const override { return descriptors_; }
  usb::Speed speed() const override { return usb::Speed::kFull; }
  usb::BulkResult transfer_out(uint8_t endpoint, std::span<const uint8_t> data) override;
  usb::BulkResult transfer_in(uint8_t endpoint, size_t max_length) override;

  HidDisplayDevice& device() { return device_; }
  const HidDisplayDevice& device() const { return device_; }
  HidUsbFaults& faults() { return faults_; }

 protected:
  usb::ControlResult on_control(const usb::SetupPacket& setup, std::span<const uint8_t> out) override;

 private:
  // The fault to apply to this output report, if it is the one that should fail.
  HidUsbFault take_blit_fault();

  HidDisplayDevice device_;
  HidUsbOptions options_;
  usb::Descriptors descriptors_;
  HidUsbFaults faults_;
};

}  // namespace phosphor::sim
