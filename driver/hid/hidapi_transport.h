// HidapiTransport: the Transport for HID Auxiliary Displays, through hidapi-libusb.
//
// Opening reads the interface's report descriptor (driver/hid/usb_hid_interface.h),
// parses it (report_descriptor.h), finds the bitmapped-display usages
// (auxdisplay_layout.h), opens the interface with hid_open_path and reads Bitmap Size
// X/Y, Bit Depth Format and Max Blit Size with GET_REPORT(Feature). A push sends the
// damaged rectangle as Blit Reports (hid_write, the interrupt OUT endpoint or
// SET_REPORT(Output)), each carrying at most the report's Blit Data capacity.
//
// Errors: hidapi-libusb 0.13 returns only -1 and its hid_error() text is a placeholder
// ("hid_error is not implemented yet"); phosphor quotes it and adds what it can establish
// itself: a short transfer from the returned length, a disconnect from the device's
// sysfs node having gone, a timeout from the elapsed time against hidapi's fixed 1000 ms.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "driver/hid/auxdisplay_layout.h"
#include "driver/transport.h"

namespace phosphor::hid {

class UsbHidInterface;

struct HidDeviceInfo {
  std::string path;  // hidapi path, the PATH of --to hid:PATH
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  int interface_number = -1;
  std::string manufacturer, product, serial;
};

// Every HID interface hidapi-libusb sees. Throws Error(kIo) when hidapi cannot start.
std::vector<HidDeviceInfo> list_hid_devices();

// A HID interface as `phosphor list devices` shows it: a bitmapped display with what it
// reports, or why it is not one (or could not be asked).
struct HidDisplayListing {
  HidDeviceInfo device;
  bool is_display = false;  // the fields below hold the device's attributes
  int width = 0, height = 0, bits_per_pixel = 0;
  size_t blit_capacity = 0;  // Blit Data bytes per report
  bool brightness = false;
  std::string note;  // when !is_display: "not a bitmapped display ...", the open error, ...
};

// Probes every HID interface without detaching kernel drivers (an interface a driver
// holds is listed as such, not probed). Throws Error(kIo) when hidapi cannot start.
std::vector<HidDisplayListing> list_hid_displays();

struct HidOptions {
  // The display spec whose levels (and name) describe the device; its size must match
  // the device's Bitmap Size and its levels must fit the Bit Depth Format. Without one,
  // the device is taken as 2^depth linearly spaced levels.
  std::optional<DisplaySpec> display;
};

class HidapiTransport final : public Transport {
 public:
  // Opens the HID Auxiliary Display at hidapi `path`, or, with an empty path, the first
  // one among HID interfaces no kernel driver holds. Throws phosphor::Error naming the
  // device and the problem (kNotFound, kAccess, kProtocol, kUnsupported, kLimit, ...):
  // with no path, kNotFound lists the interfaces that were skipped and why, and kAccess
  // (with the udev fix) when permission was what kept every display out of reach.
  static std::unique_ptr<HidapiTransport> open(const std::string& path, const HidOptions& options = {});
  ~HidapiTransport() override;

  std::string name() const override { return "hid:" + path_; }
  const DisplaySpec& display() const override { return spec_; }
  // Sends `damage` of `frame` as Blit Reports; an empty damage sends nothing. After a
  // failed push the next push resends the whole frame, since the device may hold any
  // mixture of the two frames.
  Status push(const LevelFrame& frame, const Rect& damage) override;

  const AuxDisplayLayout& layout() const { return layout_; }
  int bits_per_pixel() const { return bits_per_pixel_; }
  size_t blit_capacity() const { return blit_capacity_; }
  bool has_brightness() const { return layout_.brightness.has_value(); }
  // Sets Display Brightness to `percent` (0..100) of the device's logical range.
  // kUnsupported when the device offers no brightness.
  Status set_brightness(double percent);

  struct Stats {
    uint64_t pushes = 0;
    uint64_t reports = 0;  // Blit Reports written
    uint64_t bytes = 0;    // bytes handed to hid_write
    uint64_t pixels = 0;   // pixels carried
  };
  const Stats& stats() const { return stats_; }

 private:
  friend std::vector<HidDisplayListing> list_hid_displays();
  HidapiTransport() = default;
  // The second half of open(): `usb` is the interface at `path`, `descriptor` its report
  // descriptor; parses it, hands the interface to hidapi and reads the attributes.
  static std::unique_ptr<HidapiTransport> open_interface(const std::string& path, std::unique_ptr<UsbHidInterface> usb,
                                                         const std::vector<uint8_t>& descriptor,
                                                         const HidOptions& options);
  void read_attributes();
  Status failure(const std::string& what, int result, size_t expected, double elapsed_ms);

  struct Device;
  std::unique_ptr<Device> device_;
  std::string path_;
  AuxDisplayLayout layout_;
  DisplaySpec spec_;
  int bits_per_pixel_ = 1;
  size_t blit_capacity_ = 0;
  bool resend_all_ = true;
  Stats stats_;
};

}  // namespace phosphor::hid
