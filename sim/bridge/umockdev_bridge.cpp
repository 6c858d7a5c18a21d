#include "sim/bridge/umockdev_bridge.h"

#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <umockdev.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <list>
#include <map>

#include "driver/error.h"

namespace phosphor::sim::bridge {

namespace {

// A URB the host submitted, with the device's answer kept until the host reaps it (the
// answer is written into the host's memory only at reap time, as the kernel does).
struct Urb {
  UMockdevIoctlData* urb = nullptr;     // the host's struct usbdevfs_urb
  UMockdevIoctlData* buffer = nullptr;  // what urb->buffer points at
  uint8_t type = 0;
  uint8_t endpoint = 0;
  size_t buffer_length = 0;
  int status = 0;  // negative errno, as usbdevfs reports it
  size_t actual = 0;
  size_t data_offset = 0;  // 8 for control (after the SETUP packet)
  std::vector<uint8_t> in_data;
};

void release(Urb& u) {
  if (u.buffer) g_object_unref(u.buffer);
  if (u.urb) g_object_unref(u.urb);
  u.buffer = u.urb = nullptr;
}

}  // namespace

// The URBs of one open file description of the device node. usbdevfs keeps them per
// open file: a handle reaps only what it submitted, DISCARDURB finds only its own URBs,
// and closing the file cancels what it left pending. umockdev's preload opens one
// socket connection per open(), so its UMockdevIoctlClient is exactly that file (dup()ed
// descriptors share it, as they share the kernel's file). umockdev 0.17 signals nothing
// when a client closes (no "client-vanished", no notify); its "connected" property just
// turns false, so closed files are swept (sweep_closed_files) whenever the bridge runs.
struct OpenFile {
  std::deque<Urb> done;  // answered, waiting to be reaped
  std::list<Urb> held;   // unanswered: the device did not respond (yet)
};

void release(OpenFile& f) {
  for (Urb& u : f.done) release(u);
  for (Urb& u : f.held) release(u);
  f.done.clear();
  f.held.clear();
}

struct Slot {
  UmockdevBridge::Impl* impl = nullptr;
  std::shared_ptr<usb::UsbDevice> device;
  std::string devnode, syspath;
  UMockdevIoctlBase* handler = nullptr;
  bool connected = true;
  std::string kernel_driver;
  std::map<UMockdevIoctlClient*, OpenFile> files;  // each client referenced while listed
  UrbCounters counters;
};

struct UmockdevBridge::Impl {
  UMockdevTestbed* testbed = nullptr;
  std::mutex mutex;  // guards every Slot and every device call
  std::map<std::string, std::unique_ptr<Slot>> slots;
  std::map<int, int> next_devnum;  // per bus

  void disconnect(Slot& slot);  // with mutex held
};

namespace {

int status_errno(usb::TransferStatus status) {
  switch (status) {
    case usb::TransferStatus::kOk: return 0;
    case usb::TransferStatus::kStall: return -EPIPE;
    case usb::TransferStatus::kDisconnected: return -ESHUTDOWN;
    case usb::TransferStatus::kNoResponse: return 0;  // held, not completed
  }
  return -EIO;
}

// Runs the device for a freshly submitted URB; returns false when the device does not
// answer (the URB is then held until the host discards it).
bool answer(Slot& slot, Urb& u, const uint8_t* buf) {
  usb::UsbDevice& dev = *slot.device;
  const bool in = (u.endpoint & 0x80) != 0;
  if (u.type == USBDEVFS_URB_TYPE_CONTROL) {
    ++slot.counters.control;
    if (u.buffer_length < 8) {
      u.status = -EINVAL;
      return true;
    }
    const usb::SetupPacket setup = usb::SetupPacket::parse(buf);
    u.data_offset = 8;
    const size_t data_room = std::min<size_t>(setup.length, u.buffer_length - 8);
    std::span<const uint8_t> out;
    if (!setup.device_to_host()) out = std::span<const uint8_t>(buf + 8, data_room);
    usb::ControlResult r = dev.control(setup, out);
    if (r.status == usb::TransferStatus::kNoResponse) return false;
    u.status = status_errno(r.status);
    if (r.status == usb::TransferStatus::kDisconnected) slot.impl->disconnect(slot);
    if (u.status == 0) {
      if (setup.device_to_host()) {
        u.in_data = std::move(r.data);
        if (u.in_data.size() > data_room) u.in_data.resize(data_room);
        u.actual = u.in_data.size();
      } else {
        u.actual = data_room;
      }
    }
    return true;
  }
  if (u.type == USBDEVFS_URB_TYPE_BULK || u.type == USBDEVFS_URB_TYPE_INTERRUPT) {
    usb::BulkResult r;
    if (in) {
      r = dev.transfer_in(u.endpoint, u.buffer_length);
    } else {
      r = dev.transfer_out(u.endpoint, std::span<const uint8_t>(buf, u.buffer_length));
    }
    if (r.status == usb::TransferStatus::kNoResponse) return false;
    u.status = status_errno(r.status);
    if (r.status == usb::TransferStatus::kDisconnected) slot.impl->disconnect(slot);
    if (in) {
      if (r.data.size() > u.buffer_length) {
        u.status = -EOVERFLOW;  // babble: the device sent more than the host asked for
        r.data.resize(u.buffer_length);
      }
      u.in_data = std::move(r.data);
      u.actual = u.in_data.size();
    } else {
      u.actual = std::min(r.actual, u.buffer_length);
      slot.counters.bulk_out_bytes += u.actual;
    }
    return true;
  }
  u.status = -EINVAL;  // isochronous: no simulated device uses it
  return true;
}

// Polls the file's held IN transfers again (a device that had nothing to send may have
// data now).
void retry_held_in(Slot& slot, OpenFile& file) {
  for (auto it = file.held.begin(); it != file.held.end();) {
    if (!(it->endpoint & 0x80) || it->type == USBDEVFS_URB_TYPE_CONTROL) {
      ++it;
      continue;
    }
    if (answer(slot, *it, nullptr)) {
      file.done.push_back(*it);
      it = file.held.erase(it);
    } else {
      ++it;
    }
  }
}

void complete_reap(UMockdevIoctlClient* client, UMockdevIoctlData* arg, Urb u) {
  auto* urb = reinterpret_cast<usbdevfs_urb*>(u.urb->data);
  urb->status = u.status;
  urb->actual_length = static_cast<int>(u.actual);
  if (!u.in_data.empty() && u.buffer) {
    const size_t room = static_cast<size_t>(u.buffer->data_len) - u.data_offset;
    std::memcpy(u.buffer->data + u.data_offset, u.in_data.data(), std::min(room, u.in_data.size()));
  }
  umockdev_ioctl_data_set_ptr(arg, 0, u.urb);
  umockdev_ioctl_client_complete(client, 0, 0);
  release(u);
}

// Drops the files whose descriptors were closed: the kernel kills their pending URBs, and
// nobody can reap them any more. Counted as discarded.
void sweep_closed_files(Slot& slot) {
  for (auto it = slot.files.begin(); it != slot.files.end();) {
    if (umockdev_ioctl_client_get_connected(it->first)) {
      ++it;
      continue;
    }
    slot.counters.discarded += it->second.held.size();
    release(it->second);
    g_object_unref(it->first);
    it = slot.files.erase(it);
  }
}

// The URB lists of `client`'s open file, created when the file first issues an ioctl.
OpenFile& open_file(Slot& slot, UMockdevIoctlClient* client) {
  auto [it, inserted] = slot.files.try_emplace(client);
  if (inserted) g_object_ref(client);  // so the key cannot be reused while listed
  return it->second;
}

gboolean on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer user_data) {
  Slot& slot = *static_cast<Slot*>(user_data);
  std::lock_guard lock(slot.impl->mutex);
  sweep_closed_files(slot);
  OpenFile& file = open_file(slot, client);
  const gulong request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  GError* error = nullptr;
  UMockdevIoctlData* data = nullptr;
  const gsize size = _IOC_SIZE(request);
  if (size) data = umockdev_ioctl_data_resolve(arg, 0, size, &error);
  if (size && !data) {
    if (error) g_error_free(error);
    umockdev_ioctl_client_complete(client, -1, EFAULT);
    return TRUE;
  }
  auto finish = [&](long result, int err) {
    umockdev_ioctl_client_complete(client, result, err);
    if (data) g_object_unref(data);
    return TRUE;
  };

  switch (request) {
    case USBDEVFS_GET_CAPABILITIES:
      *reinterpret_cast<uint32_t*>(data->data) =
          USBDEVFS_CAP_BULK_CONTINUATION | USBDEVFS_CAP_NO_PACKET_SIZE_LIM |
          USBDEVFS_CAP_ZERO_PACKET | USBDEVFS_CAP_REAP_AFTER_DISCONNECT;
      return finish(0, 0);
    case USBDEVFS_REAPURB:
    case USBDEVFS_REAPURBNDELAY: {
      if (file.done.empty()) retry_held_in(slot, file);
      if (file.done.empty()) return finish(-1, slot.connected ? EAGAIN : ENODEV);
      Urb u = file.done.front();
      file.done.pop_front();
      ++slot.counters.reaped;
      complete_reap(client, data, u);
      g_object_unref(data);
      return TRUE;
    }
    default:
      break;
  }
  if (!slot.connected) return finish(-1, ENODEV);

  switch (request) {
    case USBDEVFS_CLAIMINTERFACE: {
      const unsigned ifno = *reinterpret_cast<unsigned*>(data->data);
      if (ifno == 0 && !slot.kernel_driver.empty()) return finish(-1, EBUSY);
      return finish(0, 0);
    }
    case USBDEVFS_RELEASEINTERFACE:
    case USBDEVFS_SETINTERFACE:
    case USBDEVFS_CLEAR_HALT:
    case USBDEVFS_RESETEP:
      return finish(0, 0);
    case USBDEVFS_SETCONFIGURATION:
    case USBDEVFS_RESET:
      slot.device->on_reset();
      return finish(0, 0);
    case USBDEVFS_GETDRIVER: {
      auto* g = reinterpret_cast<usbdevfs_getdriver*>(data->data);
      if (g->interface != 0 || slot.kernel_driver.empty()) return finish(-1, ENODATA);
      std::snprintf(g->driver, sizeof g->driver, "%s", slot.kernel_driver.c_str());
      return finish(0, 0);
    }
    case USBDEVFS_IOCTL: {
      auto* io = reinterpret_cast<usbdevfs_ioctl*>(data->data);
      if (io->ifno != 0) return finish(-1, EINVAL);
      if (io->ioctl_code == static_cast<int>(USBDEVFS_DISCONNECT)) {
        if (slot.kernel_driver.empty()) return finish(-1, ENODATA);
        slot.kernel_driver.clear();
        return finish(0, 0);
      }
      if (io->ioctl_code == static_cast<int>(USBDEVFS_CONNECT)) return finish(0, 0);
      return finish(-1, ENOTTY);
    }
    case USBDEVFS_DISCONNECT_CLAIM: {
      auto* dc = reinterpret_cast<usbdevfs_disconnect_claim*>(data->data);
      if (dc->interface != 0) return finish(0, 0);
      const bool except = (dc->flags & USBDEVFS_DISCONNECT_CLAIM_EXCEPT_DRIVER) != 0;
      const bool only = (dc->flags & USBDEVFS_DISCONNECT_CLAIM_IF_DRIVER) != 0;
      const bool same = slot.kernel_driver == dc->driver;
      if (!slot.kernel_driver.empty() && !(except && same) && !(only && !same)) {
        slot.kernel_driver.clear();
      }
      return finish(slot.kernel_driver.empty() ? 0 : -1, slot.kernel_driver.empty() ? 0 : EBUSY);
    }
    case USBDEVFS_SUBMITURB: {
      const auto* uu = reinterpret_cast<const usbdevfs_urb*>(data->data);
      if (uu->buffer_length < 0) return finish(-1, EINVAL);
      Urb u;
      u.type = uu->type;
      u.endpoint = uu->endpoint;
      u.buffer_length = static_cast<size_t>(uu->buffer_length);
      if (u.buffer_length > 0) {
        u.buffer = umockdev_ioctl_data_resolve(data, offsetof(usbdevfs_urb, buffer),
                                               u.buffer_length, &error);
        if (!u.buffer) {
          if (error) g_error_free(error);
          return finish(-1, EFAULT);
        }
      }
      u.urb = data;
      g_object_ref(u.urb);
      ++slot.counters.submitted;
      const uint8_t* bytes = u.buffer ? u.buffer->data : nullptr;
      if (answer(slot, u, bytes)) {
        file.done.push_back(u);
      } else {
        file.held.push_back(u);
      }
      return finish(0, 0);
    }
    case USBDEVFS_DISCARDURB: {
      // The host cancels a URB (libusb does on timeout): the kernel gives it back with
      // -ENOENT at the next reap. The ioctl argument is the URB's address in the host.
      const gulong addr = *reinterpret_cast<const gulong*>(arg->data);
      for (auto it = file.held.begin(); it != file.held.end(); ++it) {
        if (it->urb->client_addr == addr) {
          it->status = -ENOENT;
          it->actual = 0;
          file.done.push_back(*it);
          file.held.erase(it);
          ++slot.counters.discarded;
          return finish(0, 0);
        }
      }
      return finish(-1, EINVAL);  // already completed
    }
    default:
      std::fprintf(stderr, "umockdev bridge: unhandled usbdevfs ioctl 0x%lx on %s\n", request,
                   slot.devnode.c_str());
      return finish(-1, ENOTTY);
  }
}

std::string hex(const std::vector<uint8_t>& bytes) {
  static const char* digits = "0123456789ABCDEF";
  std::string s;
  for (uint8_t b : bytes) {
    s += digits[b >> 4];
    s += digits[b & 15];
  }
  return s;
}

}  // namespace

void UmockdevBridge::Impl::disconnect(Slot& slot) {
  if (!slot.connected) return;
  slot.connected = false;
  for (auto& [client, file] : slot.files) {
    for (Urb& u : file.held) {
      u.status = -ESHUTDOWN;
      u.actual = 0;
      file.done.push_back(u);
    }
    file.held.clear();
  }
  umockdev_testbed_uevent(testbed, slot.syspath.c_str(), "remove");
  umockdev_testbed_remove_device(testbed, slot.syspath.c_str());
}

bool UmockdevBridge::preload_active() {
  const char* preload = std::getenv("LD_PRELOAD");
  return preload && std::strstr(preload, "libumockdev-preload") != nullptr;
}

UmockdevBridge::UmockdevBridge() : impl_(std::make_unique<Impl>()) {
  if (!preload_active()) {
    throw Error(ErrorCode::kUnsupported,
                "the umockdev bridge needs libumockdev-preload.so.0 in this process; run under "
                "'umockdev-wrapper' (Debian package umockdev), or with "
                "LD_PRELOAD=$(gcc -print-file-name=libasan.so):libumockdev-preload.so.0 under ASan");
  }
  impl_->testbed = umockdev_testbed_new();
}

UmockdevBridge::~UmockdevBridge() {
  for (auto& [node, slot] : impl_->slots) {
    GError* error = nullptr;
    umockdev_testbed_detach_ioctl(impl_->testbed, node.c_str(), &error);
    if (error) g_error_free(error);
    g_object_unref(slot->handler);
    for (auto& [client, file] : slot->files) {
      release(file);
      g_object_unref(client);
    }
  }
  g_object_unref(impl_->testbed);
}

std::string UmockdevBridge::plug(std::shared_ptr<usb::UsbDevice> device, const PlugOptions& options) {
  std::lock_guard lock(impl_->mutex);
  const usb::Descriptors& d = device->descriptors();
  if (d.device.size() != 18 || d.configuration.size() < 9) {
    throw Error(ErrorCode::kInternal, "simulated device has no valid device/configuration descriptor");
  }
  int& next = impl_->next_devnum[options.bus];
  if (next == 0) next = 2;  // 1 is the root hub
  const int devnum = options.devnum ? options.devnum : next;
  next = devnum + 1;
  char node[64], port[32];
  std::snprintf(node, sizeof node, "/dev/bus/usb/%03d/%03d", options.bus, devnum);
  std::snprintf(port, sizeof port, "%d-%d", options.bus, devnum);
  if (impl_->slots.count(node)) {
    throw Error(ErrorCode::kInternal, std::string("device number already used: ") + node);
  }

  char vidpid[64];
  std::snprintf(vidpid, sizeof vidpid, "%x/%x/%x", d.vendor_id(), d.product_id(), d.bcd_device());
  std::string rec;
  rec += "P: /devices/pci0000:00/0000:00:14.0/usb" + std::to_string(options.bus) + "/" + port + "\n";
  rec += std::string("N: ") + (node + 5) + "\n";
  rec += std::string("E: DEVNAME=") + node + "\nE: DEVTYPE=usb_device\nE: DRIVER=usb\n";
  rec += std::string("E: PRODUCT=") + vidpid + "\nE: SUBSYSTEM=usb\n";
  rec += "E: BUSNUM=" + std::string(node + 13, 3) + "\nE: DEVNUM=" + std::string(node + 17, 3) + "\n";
  rec += "E: MAJOR=189\nE: MINOR=" + std::to_string((options.bus - 1) * 128 + devnum - 1) + "\n";
  char attrs[512];
  std::snprintf(attrs, sizeof attrs,
                "A: busnum=%d\nA: devnum=%d\nA: speed=%s\nA: idVendor=%04x\nA: idProduct=%04x\n"
                "A: bcdDevice=%04x\nA: bDeviceClass=%02x\nA: bConfigurationValue=%d\n"
                "A: bNumConfigurations=1\nA: bNumInterfaces=%2d\n",
                options.bus, devnum, device->speed() == usb::Speed::kHigh ? "480" : "12",
                d.vendor_id(), d.product_id(), d.bcd_device(), d.device_class(),
                d.configuration_value(), d.interface_count());
  rec += attrs;
  const char* names[] = {"manufacturer", "product", "serial"};
  for (size_t i = 0; i < d.strings.size() && i < 3; ++i) {
    if (!d.strings[i].empty()) rec += std::string("A: ") + names[i] + "=" + d.strings[i] + "\n";
  }
  std::vector<uint8_t> all = d.device;
  all.insert(all.end(), d.configuration.begin(), d.configuration.end());
  rec += "H: descriptors=" + hex(all) + "\n";

  GError* error = nullptr;
  if (!umockdev_testbed_add_from_string(impl_->testbed, rec.c_str(), &error)) {
    std::string msg = error ? error->message : "?";
    if (error) g_error_free(error);
    throw Error(ErrorCode::kInternal, "umockdev could not add " + std::string(node) + ": " + msg);
  }
  auto slot = std::make_unique<Slot>();
  slot->impl = impl_.get();
  slot->device = std::move(device);
  slot->devnode = node;
  slot->syspath = "/sys/devices/pci0000:00/0000:00:14.0/usb" + std::to_string(options.bus) + "/" + port;
  slot->kernel_driver = options.kernel_driver;
  slot->handler = umockdev_ioctl_base_new();
  g_signal_connect(slot->handler, "handle-ioctl", G_CALLBACK(on_ioctl), slot.get());
  if (!umockdev_testbed_attach_ioctl(impl_->testbed, node, slot->handler, &error)) {
    std::string msg = error ? error->message : "?";
    if (error) g_error_free(error);
    g_object_unref(slot->handler);
    throw Error(ErrorCode::kInternal, "umockdev could not attach to " + std::string(node) + ": " + msg);
  }
  umockdev_testbed_uevent(impl_->testbed, slot->syspath.c_str(), "add");
  impl_->slots[node] = std::move(slot);
  return node;
}

void UmockdevBridge::unplug(const std::string& devnode) {
  std::lock_guard lock(impl_->mutex);
  auto it = impl_->slots.find(devnode);
  if (it == impl_->slots.end()) return;
  impl_->disconnect(*it->second);
}

bool UmockdevBridge::plugged(const std::string& devnode) const {
  std::lock_guard lock(impl_->mutex);
  auto it = impl_->slots.find(devnode);
  return it != impl_->slots.end() && it->second->connected;
}

std::string UmockdevBridge::kernel_driver(const std::string& devnode) const {
  std::lock_guard lock(impl_->mutex);
  auto it = impl_->slots.find(devnode);
  return it == impl_->slots.end() ? "" : it->second->kernel_driver;
}

UrbCounters UmockdevBridge::counters(const std::string& devnode) const {
  std::lock_guard lock(impl_->mutex);
  auto it = impl_->slots.find(devnode);
  if (it == impl_->slots.end()) return {};
  sweep_closed_files(*it->second);
  return it->second->counters;
}

std::string UmockdevBridge::root_dir() const {
  gchar* dir = umockdev_testbed_get_root_dir(impl_->testbed);
  std::string out = dir ? dir : "";
  g_free(dir);
  return out;
}

std::mutex& UmockdevBridge::device_mutex() { return impl_->mutex; }

}  // namespace phosphor::sim::bridge
