#include "driver/usb/libusb_link.h"

#include <libusb.h>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "driver/usb/libusb_error.h"

namespace phosphor::usb {

namespace {

std::string request_text(const char* direction, uint8_t request) {
  char b[40];
  std::snprintf(b, sizeof b, "control %s request 0x%02x", direction, request);
  return b;
}

std::string where(const DeviceIdentity& id) {
  char b[64];
  std::snprintf(b, sizeof b, "usb %03d:%03d %04x:%04x", id.bus, id.address, id.vendor_id, id.product_id);
  return b;
}

std::vector<InterfaceInfo> read_interfaces(libusb_device* dev) {
  std::vector<InterfaceInfo> out;
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_active_config_descriptor(dev, &config) != 0 &&
      libusb_get_config_descriptor(dev, 0, &config) != 0) {
    return out;
  }
  for (int i = 0; i < config->bNumInterfaces; ++i) {
    const libusb_interface& itf = config->interface[i];
    if (itf.num_altsetting < 1) continue;
    const libusb_interface_descriptor& alt = itf.altsetting[0];
    InterfaceInfo info;
    info.number = alt.bInterfaceNumber;
    info.interface_class = alt.bInterfaceClass;
    for (int e = 0; e < alt.bNumEndpoints; ++e) {
      info.endpoints.push_back({alt.endpoint[e].bEndpointAddress, alt.endpoint[e].bmAttributes,
                                alt.endpoint[e].wMaxPacketSize});
    }
    out.push_back(std::move(info));
  }
  libusb_free_config_descriptor(config);
  return out;
}

std::string read_string(libusb_device_handle* h, uint8_t index) {
  if (index == 0) return "";
  unsigned char buf[256] = {};
  const int n = libusb_get_string_descriptor_ascii(h, index, buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string s(reinterpret_cast<char*>(buf), static_cast<size_t>(n));
  // A device's strings go into terminals and logs: keep them printable.
  for (char& c : s) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return s;
}

DeviceIdentity identity_of(libusb_device* dev, const libusb_device_descriptor& dd) {
  DeviceIdentity id;
  id.vendor_id = dd.idVendor;
  id.product_id = dd.idProduct;
  id.bus = libusb_get_bus_number(dev);
  id.address = libusb_get_device_address(dev);
  return id;
}

void read_strings(libusb_device_handle* h, const libusb_device_descriptor& dd, DeviceIdentity& id) {
  id.manufacturer = read_string(h, dd.iManufacturer);
  id.product = read_string(h, dd.iProduct);
  id.serial = read_string(h, dd.iSerialNumber);
}

bool has_vendor_interface(const std::vector<InterfaceInfo>& itfs) {
  return std::any_of(itfs.begin(), itfs.end(),
                     [](const InterfaceInfo& i) { return i.interface_class == gud::kInterfaceClass; });
}

int length_for_libusb(size_t n) {
  return static_cast<int>(std::min<size_t>(n, static_cast<size_t>(std::numeric_limits<int>::max())));
}

}  // namespace

Status LibusbContext::create(std::shared_ptr<LibusbContext>& out) {
  auto c = std::shared_ptr<LibusbContext>(new LibusbContext());
  const int rc = libusb_init(&c->ctx_);
  if (rc != 0) {
    c->ctx_ = nullptr;
    return libusb_status(rc, "libusb_init");
  }
  out = std::move(c);
  return Status::Ok();
}

LibusbContext::~LibusbContext() {
  if (ctx_) libusb_exit(ctx_);
}

LibusbLink::LibusbLink(std::shared_ptr<LibusbContext> ctx, libusb_device_handle* handle,
                       DeviceIdentity identity, std::vector<InterfaceInfo> interfaces)
    : ctx_(std::move(ctx)), handle_(handle), identity_(std::move(identity)),
      interfaces_(std::move(interfaces)) {}

LibusbLink::~LibusbLink() {
  for (int i : claimed_) libusb_release_interface(handle_, i);
  libusb_close(handle_);
}

std::string LibusbLink::describe() const { return where(identity_); }

Status LibusbLink::claim(uint8_t interface) {
  // Where gud.ko (or another driver) is bound, libusb detaches it while we hold the
  // interface and re-attaches it on release; platforms without detach say NOT_SUPPORTED.
  const int detach = libusb_set_auto_detach_kernel_driver(handle_, 1);
  if (detach != 0 && detach != LIBUSB_ERROR_NOT_SUPPORTED) {
    return libusb_status(detach, "enable kernel-driver detach on " + describe());
  }
  const int rc = libusb_claim_interface(handle_, interface);
  if (rc != 0) return libusb_status(rc, "claim interface " + std::to_string(interface) + " of " + describe());
  claimed_.push_back(interface);
  return Status::Ok();
}

Status LibusbLink::control_in(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                              std::span<uint8_t> buffer, size_t& received, int timeout_ms) {
  received = 0;
  const uint16_t length = static_cast<uint16_t>(std::min<size_t>(buffer.size(), 0xffff));
  const int rc = libusb_control_transfer(handle_, request_type, request, value, index, buffer.data(),
                                         length, static_cast<unsigned>(timeout_ms));
  if (rc < 0) return libusb_status(rc, request_text("IN", request) + " to " + describe());
  received = static_cast<size_t>(rc);
  return Status::Ok();
}

Status LibusbLink::control_out(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index,
                               std::span<const uint8_t> data, int timeout_ms) {
  if (data.size() > 0xffff) return {ErrorCode::kInternal, "control OUT data over 65535 bytes"};
  // libusb takes a non-const buffer for both directions; it does not write an OUT buffer.
  const int rc = libusb_control_transfer(handle_, request_type, request, value, index,
                                         const_cast<uint8_t*>(data.data()),
                                         static_cast<uint16_t>(data.size()), static_cast<unsigned>(timeout_ms));
  if (rc < 0) return libusb_status(rc, request_text("OUT", request) + " to " + describe());
  if (static_cast<size_t>(rc) != data.size()) {
    return {ErrorCode::kIo, "control OUT to " + describe() + " sent " + std::to_string(rc) + " of " +
                                std::to_string(data.size()) + " bytes"};
  }
  return Status::Ok();
}

Status LibusbLink::bulk_out(uint8_t endpoint, std::span<const uint8_t> data, size_t& sent, int timeout_ms) {
  sent = 0;
  int transferred = 0;
  const int rc = libusb_bulk_transfer(handle_, endpoint, const_cast<uint8_t*>(data.data()),
                                      length_for_libusb(data.size()), &transferred,
                                      static_cast<unsigned>(timeout_ms));
  sent = static_cast<size_t>(std::max(transferred, 0));
  if (rc != 0) return libusb_status(rc, "bulk OUT of " + std::to_string(data.size()) + " bytes to " + describe());
  return Status::Ok();
}

Status list_usb_devices(std::vector<UsbDeviceListing>& out) {
  std::shared_ptr<LibusbContext> ctx;
  if (Status s = LibusbContext::create(ctx); !s.ok()) return s;
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx->get(), &list);
  if (n < 0) return libusb_status(static_cast<int>(n), "list USB devices");
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor dd{};
    if (libusb_get_device_descriptor(list[i], &dd) != 0) continue;
    UsbDeviceListing l;
    l.identity = identity_of(list[i], dd);
    l.interfaces = read_interfaces(list[i]);
    l.has_vendor_interface = has_vendor_interface(l.interfaces);
    l.known_gud_id = std::any_of(std::begin(gud::kDefaultIds), std::end(gud::kDefaultIds),
                                 [&](const gud::UsbId& id) { return id.vendor == dd.idVendor && id.product == dd.idProduct; });
    libusb_device_handle* h = nullptr;
    const int rc = libusb_open(list[i], &h);
    if (rc == 0) {
      read_strings(h, dd, l.identity);
      libusb_close(h);
    } else {
      l.open_error = libusb_status(rc, "open " + where(l.identity)).to_string();
    }
    out.push_back(std::move(l));
  }
  libusb_free_device_list(list, 1);
  return Status::Ok();
}

LinkOpener libusb_opener(std::vector<gud::UsbId> ids) {
  return [ids](std::vector<std::unique_ptr<UsbLink>>& candidates) -> Status {
    std::shared_ptr<LibusbContext> ctx;
    if (Status s = LibusbContext::create(ctx); !s.ok()) return s;
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(ctx->get(), &list);
    if (n < 0) return libusb_status(static_cast<int>(n), "list USB devices");
    Status first_error = Status::Ok();
    for (ssize_t i = 0; i < n; ++i) {
      libusb_device_descriptor dd{};
      if (libusb_get_device_descriptor(list[i], &dd) != 0) continue;
      const bool wanted = ids.empty() ||
                          std::any_of(ids.begin(), ids.end(), [&](const gud::UsbId& id) {
                            return id.vendor == dd.idVendor && id.product == dd.idProduct;
                          });
      if (!wanted) continue;
      std::vector<InterfaceInfo> itfs = read_interfaces(list[i]);
      if (!has_vendor_interface(itfs)) continue;
      DeviceIdentity id = identity_of(list[i], dd);
      libusb_device_handle* h = nullptr;
      const int rc = libusb_open(list[i], &h);
      if (rc != 0) {
        if (first_error.ok()) first_error = libusb_status(rc, "open " + where(id));
        continue;
      }
      read_strings(h, dd, id);
      candidates.push_back(std::make_unique<LibusbLink>(ctx, h, std::move(id), std::move(itfs)));
    }
    libusb_free_device_list(list, 1);
    if (candidates.empty() && !first_error.ok()) return first_error;
    return Status::Ok();
  };
}

std::optional<gud::UsbId> parse_usb_id(const std::string& text) {
  unsigned vid = 0, pid = 0;
  char tail = 0;
  if (text.size() != 9 || std::sscanf(text.c_str(), "%4x:%4x%c", &vid, &pid, &tail) != 2) {
    return std::nullopt;
  }
  return gud::UsbId{static_cast<uint16_t>(vid), static_cast<uint16_t>(pid)};
}

}  // namespace phosphor::usb
