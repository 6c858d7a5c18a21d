// phosphor push … --to hid[:PATH]: HID Auxiliary Display bitmapped displays through
// hidapi-libusb (driver/hid). PATH is hidapi-libusb's interface path ("1-4.2:1.0", as
// `phosphor list devices` prints it); without one, the first bitmapped display no kernel
// driver holds.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "driver/error.h"
#include "driver/hid/hidapi_transport.h"
#include "tools/phosphor/push_target.h"

namespace phosphor::cli {
namespace {

PushTarget open_hid(const PushTargetRequest& r) {
  hid::HidOptions options;
  options.display = r.display;
  PushTarget target;
  // The transport reaches the device as it opens; a failure there names the path (or
  // every interface passed over) and the fix. Reported as `push` reports a failed
  // connect: the target, then the error's name and message.
  try {
    target.transport = hid::HidapiTransport::open(r.rest, options);
  } catch (const Error& e) {
    throw Error(e.code(), "--to hid" + (r.rest.empty() ? "" : ":" + r.rest) + ": " + Status{e.code(), e.what()}.to_string());
  }
  target.connect = [] { return Status::Ok(); };
  target.finish = [](const std::string&) { return std::vector<std::string>{}; };
  return target;
}

std::string vid_pid(const hid::HidDeviceInfo& d) {
  char b[16];
  std::snprintf(b, sizeof b, "%04x:%04x", d.vendor_id, d.product_id);
  return b;
}

std::vector<std::string> list_hid() {
  std::vector<hid::HidDisplayListing> found;
  try {
    found = hid::list_hid_displays();
  } catch (const Error& e) {
    return {std::string("hid   (no HID devices can be listed here: ") + e.what() + ")"};
  }
  std::vector<std::string> lines;
  for (const hid::HidDisplayListing& l : found) {
    std::string line = "hid   " + l.device.path + " " + vid_pid(l.device);
    const std::string name = l.device.manufacturer + (l.device.manufacturer.empty() ? "" : " ") + l.device.product;
    if (!name.empty()) line += "  \"" + name + "\"";
    if (!l.is_display) {
      lines.push_back(line + "  " + l.note);
      continue;
    }
    lines.push_back(line + "  HID bitmapped display " + std::to_string(l.width) + "x" + std::to_string(l.height) +
                    ", " + std::to_string(l.bits_per_pixel) + " bpp, " + std::to_string(l.blit_capacity) +
                    " B per blit" + (l.brightness ? ", brightness" : "") + "  --to hid:" + l.device.path);
  }
  if (found.empty()) lines.push_back("hid   (no HID devices)");
  return lines;
}

PHOSPHOR_PUSH_TARGET((PushScheme{
    "hid", "hid[:PATH]      a HID Auxiliary Display (bitmapped) over hidapi; PATH as 'phosphor list devices' shows",
    open_hid, list_hid}));

}  // namespace
}  // namespace phosphor::cli
