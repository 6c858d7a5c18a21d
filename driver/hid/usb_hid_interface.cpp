#include "driver/hid/usb_hid_interface.h"

#include <libusb.h>

#include <sys/stat.h>

#include <cstdio>

#include "driver/error.h"
#include "driver/hid/report_descriptor.h"
#include "driver/protocol/hid_auxdisplay.h"
#include "driver/usb/libusb_error.h"

namespace phosphor::hid {

namespace {
constexpr unsigned kControlTimeoutMs = 1000;

std::string usb_error(int code) { return std::string(libusb_error_name(code)) + " (" + libusb_strerror(code) + ")"; }

[[noreturn]] void throw_usb(const std::string& path, const std::string& what, int code) {
  if (code == LIBUSB_ERROR_ACCESS) {
    throw Error(ErrorCode::kAccess, "HID device " + path + ": " + what +
                                        " failed: permission denied (LIBUSB_ERROR_ACCESS); " + usb::permission_fix() +
                                        "; a HID display needs a line with its own VID:PID");
  }
  if (code == LIBUSB_ERROR_NO_DEVICE) {
    throw Error(ErrorCode::kNoDevice, "HID device " + path + ": disconnected during " + what);
  }
  if (code == LIBUSB_ERROR_TIMEOUT) {
    throw Error(ErrorCode::kTimeout, "HID device " + path + ": " + what + " timed out after " +
                                         std::to_string(kControlTimeoutMs) + " ms");
  }
  if (code == LIBUSB_ERROR_BUSY) {
    throw Error(ErrorCode::kBusy, "HID device " + path + ": " + what + " failed: the interface is in use by "
                                  "another program or a kernel driver phosphor may not detach");
  }
  if (code == LIBUSB_ERROR_PIPE) {
    throw Error(ErrorCode::kPipe, "HID device " + path + ": the device stalled " + what);
  }
  throw Error(ErrorCode::kIo, "HID device " + path + ": " + what + " failed: " + usb_error(code));
}
}  // namespace

struct UsbHidInterface::Handles {
  libusb_context* context = nullptr;
  libusb_device_handle* device = nullptr;
  ~Handles() {
    if (device) libusb_close(device);
    if (context) libusb_exit(context);
  }
};

std::string hidapi_path(int bus, const std::vector<uint8_t>& ports, int configuration, int interface_number) {
  if (ports.empty()) return {};
  // Appended piece by piece: `"." + std::to_string(n)` (operator+(const char*, string&&),
  // i.e. an insert at 0) trips GCC 12's -Wrestrict false positive in libstdc++'s
  // _M_replace at -O3 (GCC bug 105329), the one warning of a Release build.
  std::string path = std::to_string(bus);
  for (size_t i = 0; i < ports.size(); ++i) {
    path += i == 0 ? '-' : '.';
    path += std::to_string(ports[i]);
  }
  path += ':';
  path += std::to_string(configuration);
  path += '.';
  path += std::to_string(interface_number);
  return path;
}

std::unique_ptr<UsbHidInterface> UsbHidInterface::open(const std::string& path, bool detach_kernel_driver) {
  std::unique_ptr<UsbHidInterface> self(new UsbHidInterface());
  self->handles_ = std::make_unique<Handles>();
  int rc = libusb_init(&self->handles_->context);
  if (rc != 0) throw_usb(path, "libusb_init", rc);

  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(self->handles_->context, &list);
  if (count < 0) throw_usb(path, "listing USB devices", static_cast<int>(count));
  libusb_device* found = nullptr;
  for (ssize_t i = 0; i < count && !found; ++i) {
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(list[i], &config) != 0) continue;
    for (int j = 0; j < config->bNumInterfaces && !found; ++j) {
      if (config->interface[j].num_altsetting < 1) continue;
      const libusb_interface_descriptor& alt = config->interface[j].altsetting[0];
      if (alt.bInterfaceClass != protocol::kInterfaceClassHid) continue;
      uint8_t ports[8];
      const int depth = libusb_get_port_numbers(list[i], ports, sizeof ports);
      if (depth <= 0) continue;
      if (hidapi_path(libusb_get_bus_number(list[i]), std::vector<uint8_t>(ports, ports + depth),
                      config->bConfigurationValue, alt.bInterfaceNumber) != path) {
        continue;
      }
      found = libusb_ref_device(list[i]);
      self->sysfs_name_ = path.substr(0, path.find(':'));
      self->interface_ = alt.bInterfaceNumber;
      // The HID class descriptor (HID 1.11 §6.2.1) sits in the interface's extra bytes;
      // walk them with every length checked.
      const unsigned char* extra = alt.extra;
      int left = alt.extra_length;
      while (left >= 2 && extra[0] >= 2 && extra[0] <= left) {
        if (extra[1] == protocol::kDescriptorTypeHid && extra[0] >= 6) {
          const int n = extra[5];
          for (int k = 0; k < n && 6 + 3 * k + 2 < extra[0]; ++k) {
            if (extra[6 + 3 * k] == protocol::kDescriptorTypeReport) {
              self->declared_descriptor_length_ =
                  static_cast<uint16_t>(extra[6 + 3 * k + 1] | (extra[6 + 3 * k + 2] << 8));
              self->has_hid_descriptor_ = true;
              break;
            }
          }
          break;
        }
        left -= extra[0];
        extra += extra[0];
      }
      for (int e = 0; e < alt.bNumEndpoints; ++e) {
        const auto& ep = alt.endpoint[e];
        if ((ep.bmAttributes & 3) == LIBUSB_TRANSFER_TYPE_INTERRUPT && !(ep.bEndpointAddress & 0x80) &&
            !self->out_endpoint_) {
          self->out_endpoint_ = ep.bEndpointAddress;
        }
      }
    }
    libusb_free_config_descriptor(config);
  }
  libusb_free_device_list(list, 1);
  if (!found) {
    throw Error(ErrorCode::kNotFound, "no HID interface at path '" + path +
                                          "'; run 'phosphor list devices' for the attached HID devices");
  }
  rc = libusb_open(found, &self->handles_->device);
  libusb_unref_device(found);
  if (rc != 0) throw_usb(path, "opening the device", rc);

  const int active = libusb_kernel_driver_active(self->handles_->device, self->interface_);
  if (active == 1) {
    if (!detach_kernel_driver) {
      self->kernel_driver_bound_ = true;
      return self;
    }
    rc = libusb_detach_kernel_driver(self->handles_->device, self->interface_);
    if (rc != 0) throw_usb(path, "detaching the kernel driver from interface " + std::to_string(self->interface_), rc);
  }
  return self;
}

UsbHidInterface::~UsbHidInterface() = default;

std::vector<uint8_t> UsbHidInterface::read_report_descriptor() {
  const std::string where = "interface " + std::to_string(interface_);
  if (!handles_) throw Error(ErrorCode::kInternal, "HID " + where + ": report descriptor read after close()");
  if (kernel_driver_bound_) {
    throw Error(ErrorCode::kBusy, "HID " + where + " is bound to a kernel driver; phosphor reads its report "
                                  "descriptor only when asked to use the device (--to hid:PATH)");
  }
  if (!has_hid_descriptor_) {
    throw Error(ErrorCode::kProtocol, "HID " + where + " has no HID class descriptor naming a report descriptor; "
                                      "the device's configuration descriptor is malformed");
  }
  if (declared_descriptor_length_ == 0) {
    throw Error(ErrorCode::kProtocol, "HID " + where + " declares an empty report descriptor");
  }
  if (declared_descriptor_length_ > kMaxReportDescriptorBytes) {
    throw Error(ErrorCode::kLimit, "HID " + where + " declares a report descriptor of " +
                                       std::to_string(declared_descriptor_length_) + " bytes, more than the " +
                                       std::to_string(kMaxReportDescriptorBytes) + "-byte limit");
  }
  int rc = libusb_claim_interface(handles_->device, interface_);
  if (rc != 0) throw_usb(where, "claiming the interface", rc);
  std::vector<uint8_t> bytes(declared_descriptor_length_);
  rc = libusb_control_transfer(handles_->device, static_cast<uint8_t>(LIBUSB_ENDPOINT_IN) | static_cast<uint8_t>(LIBUSB_RECIPIENT_INTERFACE),
                               LIBUSB_REQUEST_GET_DESCRIPTOR, protocol::kDescriptorTypeReport << 8,
                               static_cast<uint16_t>(interface_), bytes.data(),
                               static_cast<uint16_t>(bytes.size()), kControlTimeoutMs);
  libusb_release_interface(handles_->device, interface_);
  if (rc < 0) throw_usb(where, "reading the report descriptor", rc);
  if (static_cast<size_t>(rc) != bytes.size()) {
    throw Error(ErrorCode::kProtocol, "HID " + where + " sent a report descriptor of " + std::to_string(rc) +
                                          " bytes but its HID descriptor declares " + std::to_string(bytes.size()) +
                                          " (a short transfer)");
  }
  return bytes;
}

void UsbHidInterface::close() { handles_.reset(); }

bool UsbHidInterface::attached() const {
  struct stat st;
  return ::stat(("/sys/bus/usb/devices/" + sysfs_name_).c_str(), &st) == 0;
}

}  // namespace phosphor::hid
