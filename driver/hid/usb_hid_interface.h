// The USB side of a HID interface that hidapi 0.13 does not expose: fetching the report
// descriptor (hid_get_report_descriptor arrived in hidapi 0.14) and asking whether the
// device is still attached. It opens the device with its own libusb context, detaches a
// bound kernel driver where the system allows (as hidapi-libusb does when it opens),
// claims the interface only while it reads the descriptor, and keeps the handle for
// device-level requests that need no interface claim.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace phosphor::hid {

// hidapi-libusb's path for a HID interface (libusb/hid.c get_path): bus, then the port
// chain, then configuration value and interface number: "1-4.2:1.0".
std::string hidapi_path(int bus, const std::vector<uint8_t>& ports, int configuration, int interface_number);

class UsbHidInterface {
 public:
  // Opens the interface named by a hidapi-libusb path. Throws Error(kNotFound) when no
  // such HID interface exists, Error(kAccess) with the udev fix on EACCES.
  static std::unique_ptr<UsbHidInterface> open(const std::string& path, bool detach_kernel_driver);
  ~UsbHidInterface();
  UsbHidInterface(const UsbHidInterface&) = delete;
  UsbHidInterface& operator=(const UsbHidInterface&) = delete;

  // The report descriptor, its length taken from the HID class descriptor and capped at
  // kMaxReportDescriptorBytes. Throws Error(kProtocol/kLimit/kIo...) naming the problem.
  std::vector<uint8_t> read_report_descriptor();

  // Closes the libusb handle and context. Call it before another library (hidapi)
  // opens the device: the rest of the transport's I/O goes through that library alone.
  void close();

  // False once the device has left the bus: its sysfs node (/sys/bus/usb/devices/1-2)
  // is gone. Needs no open handle, so it never competes with hidapi's transfers.
  bool attached() const;

  // Whether a kernel driver was bound to the interface when we opened it (and left
  // bound because detaching was not requested).
  bool kernel_driver_bound() const { return kernel_driver_bound_; }
  int interface_number() const { return interface_; }
  uint8_t out_endpoint() const { return out_endpoint_; }

 private:
  UsbHidInterface() = default;
  struct Handles;
  std::unique_ptr<Handles> handles_;
  int interface_ = 0;
  std::string sysfs_name_;  // "1-2.3": bus and port chain
  uint16_t declared_descriptor_length_ = 0;
  bool has_hid_descriptor_ = false;
  bool kernel_driver_bound_ = false;
  uint8_t out_endpoint_ = 0;
};

}  // namespace phosphor::hid
