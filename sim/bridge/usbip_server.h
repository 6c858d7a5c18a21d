// UsbipServer: exports one simulated USB device over USB/IP (TCP, port 3240 by default), so
// any Linux host with vhci-hcd can attach it with `usbip attach -r HOST -b 1-1` and drive it
// with its own kernel drivers — for the GUD display, the kernel's gud.ko — exactly as if it
// were plugged in. Protocol: Documentation/usb/usbip_protocol.rst (big-endian on the wire):
// OP_REQ_DEVLIST / OP_REQ_IMPORT, then USBIP_CMD_SUBMIT / USBIP_CMD_UNLINK answered with
// USBIP_RET_SUBMIT / USBIP_RET_UNLINK.
//
// One client at a time (a device can be attached to one host). Transfers the device does
// not answer (TransferStatus::kNoResponse) are held until the host unlinks them; held IN
// transfers are offered to the device again every few milliseconds (interrupt polling).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "driver/error.h"
#include "sim/usb/usb_device.h"

namespace phosphor::sim::bridge {

struct UsbipServerOptions {
  std::string bind_address = "127.0.0.1";  // "0.0.0.0" to let other machines attach
  int port = 3240;                          // 0: any free port (see port())
  std::string busid = "1-1";
};

struct UsbipServerStats {
  uint64_t connections = 0;
  uint64_t imports = 0;
  uint64_t submits = 0;
  uint64_t unlinks = 0;
  uint64_t bytes_out = 0;  // host → device data
};

class UsbipServer {
 public:
  UsbipServer(std::shared_ptr<usb::UsbDevice> device, UsbipServerOptions options);
  ~UsbipServer();
  UsbipServer(const UsbipServer&) = delete;
  UsbipServer& operator=(const UsbipServer&) = delete;

  // Binds and listens; a busy port is a named error with the fix.
  Status listen();
  int port() const { return port_; }

  // Serves clients until stop(); with `once`, returns after the first client that imported
  // the device disconnects. Device calls happen under device_mutex().
  Status serve(bool once = false);
  // From any thread: makes serve() return.
  void stop();

  std::mutex& device_mutex() { return device_mutex_; }
  UsbipServerStats stats() const;
  // Called (under device_mutex) after each transfer, e.g. to save what the display shows.
  void on_transfer(std::function<void()> hook) { on_transfer_ = std::move(hook); }

 private:
  Status serve_client(int fd, bool& imported);

  std::shared_ptr<usb::UsbDevice> device_;
  UsbipServerOptions options_;
  int listen_fd_ = -1;
  int wake_fds_[2] = {-1, -1};
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::mutex device_mutex_;
  mutable std::mutex stats_mutex_;
  UsbipServerStats stats_;
  std::function<void()> on_transfer_;
};

// The 312-byte usbip_usb_device record for `d` (shared by the server and test clients).
std::vector<uint8_t> usbip_device_record(const usb::Descriptors& d, usb::Speed speed, const std::string& busid);

}  // namespace phosphor::sim::bridge
