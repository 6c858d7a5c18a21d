// UmockdevBridge: plugs simulated USB devices (sim/usb UsbDevice) into umockdev's
// usbdevfs emulation, so the *unmodified* libusb in this process — and hidapi-libusb on
// top of it — enumerates them through udev/sysfs, opens /dev/bus/usb/BBB/DDD and talks to
// them with real usbdevfs ioctls (SUBMITURB / REAPURB / DISCARDURB, claim, detach …).
//
// Needs the process to run with libumockdev-preload.so.0 preloaded (umockdev-wrapper, or
// LD_PRELOAD=libasan.so:libumockdev-preload.so.0 under ASan); the constructor throws
// Error(kUnsupported) with that fix otherwise. Create the bridge (and plug devices) before
// libusb_init(), as libusb reads the device list through the redirected /sys.
//
// Timeouts, stalls, short transfers and disconnects the device reports (TransferStatus)
// become what the kernel would give libusb: held URBs the host must cancel, -EPIPE,
// short actual_length, and ENODEV/-ESHUTDOWN plus a udev "remove" event.
//
// As in usbdevfs, URBs belong to the open file they were submitted on: several handles on
// one device (two libusb handles, or libusb and hidapi) each reap and discard only their
// own, and URBs still pending when a file is closed are cancelled.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "sim/usb/usb_device.h"

namespace phosphor::sim::bridge {

struct PlugOptions {
  int bus = 1;
  int devnum = 0;             // 0: the next free number on the bus
  std::string kernel_driver;  // a driver bound to interface 0 (e.g. "gud"), detachable by libusb
};

struct UrbCounters {
  uint64_t submitted = 0;
  uint64_t reaped = 0;
  uint64_t discarded = 0;  // cancelled by DISCARDURB, or pending when their file was closed
  uint64_t control = 0;
  uint64_t bulk_out_bytes = 0;
};

class UmockdevBridge {
 public:
  UmockdevBridge();
  ~UmockdevBridge();
  UmockdevBridge(const UmockdevBridge&) = delete;
  UmockdevBridge& operator=(const UmockdevBridge&) = delete;

  // Adds the device to the emulated bus and answers its usbdevfs node; returns the node
  // ("/dev/bus/usb/001/002"). Sends a udev "add" event for hot-plug listeners.
  std::string plug(std::shared_ptr<usb::UsbDevice> device, const PlugOptions& options = {});
  // Hot-unplug: pending transfers end with -ESHUTDOWN, later ioctls fail with ENODEV, the
  // sysfs entry goes away and a udev "remove" event is sent.
  void unplug(const std::string& devnode);
  bool plugged(const std::string& devnode) const;

  // The driver currently bound to interface 0 ("" after libusb detached it).
  std::string kernel_driver(const std::string& devnode) const;
  UrbCounters counters(const std::string& devnode) const;

  // The testbed's root ($UMOCKDEV_DIR): emulated /sys and /dev live below it.
  std::string root_dir() const;

  // Held while the bridge calls a device; take it to read device state from a test thread.
  std::mutex& device_mutex();

  // True when libumockdev-preload is loaded into this process.
  static bool preload_active();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace phosphor::sim::bridge
