#include "driver/hid/hidapi_transport.h"

#include <hidapi/hidapi.h>

#include <chrono>
#include <cmath>
#include <set>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/hid/blit.h"
#include "driver/hid/report_bits.h"
#include "driver/hid/usb_hid_interface.h"
#include "driver/limits.h"

namespace phosphor::hid {
namespace {

constexpr double kHidapiTimeoutMs = 1000;  // hidapi-libusb's fixed timeout for writes and control transfers

std::string utf8(const wchar_t* text) {
  std::string out;
  if (!text) return out;
  for (; *text; ++text) {
    const auto c = static_cast<uint32_t>(*text);
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

void init_hidapi() {
  if (hid_init() != 0) {
    throw Error(ErrorCode::kIo, "hidapi could not start (hid_init failed: " + utf8(hid_error(nullptr)) +
                                    "); check that libusb can reach /dev/bus/usb");
  }
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

struct HidapiTransport::Device {
  std::unique_ptr<UsbHidInterface> usb;
  hid_device* hid = nullptr;
  ~Device() {
    if (hid) hid_close(hid);
  }
};

std::vector<HidDeviceInfo> list_hid_devices() {
  init_hidapi();
  std::vector<HidDeviceInfo> out;
  hid_device_info* all = hid_enumerate(0, 0);
  for (const hid_device_info* d = all; d; d = d->next) {
    HidDeviceInfo info;
    info.path = d->path ? d->path : "";
    info.vendor_id = d->vendor_id;
    info.product_id = d->product_id;
    info.interface_number = d->interface_number;
    info.manufacturer = utf8(d->manufacturer_string);
    info.product = utf8(d->product_string);
    info.serial = utf8(d->serial_number);
    out.push_back(std::move(info));
  }
  hid_free_enumeration(all);
  return out;
}

std::unique_ptr<HidapiTransport> HidapiTransport::open(const std::string& requested_path, const HidOptions& options) {
  init_hidapi();
  if (!requested_path.empty()) {
    std::unique_ptr<UsbHidInterface> usb = UsbHidInterface::open(requested_path, /*detach_kernel_driver=*/true);
    const std::vector<uint8_t> descriptor = usb->read_report_descriptor();
    return open_interface(requested_path, std::move(usb), descriptor, options);
  }
  // Probe only interfaces no kernel driver holds: reading another interface's descriptor
  // would mean detaching (say) the keyboard's driver. Every interface passed over is
  // named in the error, with its reason, so an empty result is never a mystery.
  std::string skipped;
  std::string denied;
  std::string access_error;
  for (const HidDeviceInfo& info : list_hid_devices()) {
    std::unique_ptr<UsbHidInterface> usb;
    std::vector<uint8_t> bytes;
    try {
      usb = UsbHidInterface::open(info.path, /*detach_kernel_driver=*/false);
      if (usb->kernel_driver_bound()) {
        skipped += "; " + info.path + " is held by a kernel driver, not probed (name it with --to hid:" + info.path +
                   " to detach the driver and use it)";
        continue;
      }
      bytes = usb->read_report_descriptor();
      if (!has_aux_display_collection(parse(bytes.data(), bytes.size()))) {
        skipped += "; " + info.path + " is not a bitmapped display (no HID Auxiliary Display collection)";
        continue;
      }
    } catch (const Error& e) {
      if (e.code() == ErrorCode::kAccess) {
        denied += " " + info.path;
        access_error = e.what();
      } else {
        skipped += "; " + info.path + " failed: " + e.what();
      }
      continue;
    }
    return open_interface(info.path, std::move(usb), bytes, options);
  }
  if (!denied.empty()) {
    throw Error(ErrorCode::kAccess, "no HID Auxiliary Display could be opened: permission denied for" + denied +
                                        " (" + access_error + ")");
  }
  throw Error(ErrorCode::kNotFound, "no HID Auxiliary Display found" +
                                        (skipped.empty() ? std::string(" (no HID interfaces at all)")
                                                         : "; HID interfaces passed over: " + skipped.substr(2)) +
                                        "; run 'phosphor list devices'");
}

std::unique_ptr<HidapiTransport> HidapiTransport::open_interface(const std::string& path,
                                                                 std::unique_ptr<UsbHidInterface> usb,
                                                                 const std::vector<uint8_t>& descriptor,
                                                                 const HidOptions& options) {
  std::unique_ptr<HidapiTransport> t(new HidapiTransport());
  t->device_ = std::make_unique<Device>();
  t->device_->usb = std::move(usb);
  t->path_ = path;
  const std::string where = "HID device " + t->path_ + ": ";
  try {
    t->layout_ = find_aux_display_layout(parse(descriptor.data(), descriptor.size()));
  } catch (const Error& e) {
    throw Error(e.code(), where + e.what());
  }

  t->device_->usb->close();
  t->device_->hid = hid_open_path(t->path_.c_str());
  if (!t->device_->hid) {
    throw Error(ErrorCode::kIo, where + "hid_open_path failed (hidapi: \"" + utf8(hid_error(nullptr)) +
                                    "\"); another program may hold the interface");
  }
  t->read_attributes();

  if (options.display) {
    const DisplaySpec& want = *options.display;
    if (want.width != t->spec_.width || want.height != t->spec_.height) {
      throw Error(ErrorCode::kInvalidInput,
                  where + "the device is " + std::to_string(t->spec_.width) + "x" + std::to_string(t->spec_.height) +
                      " but display '" + want.name + "' is " + std::to_string(want.width) + "x" +
                      std::to_string(want.height) + "; pick a display of the device's size");
    }
    if (want.level_count() > (1 << t->bits_per_pixel_)) {
      throw Error(ErrorCode::kInvalidInput, where + "display '" + want.name + "' has " +
                                                std::to_string(want.level_count()) + " levels but the device takes " +
                                                std::to_string(t->bits_per_pixel_) + " bits per pixel");
    }
    DisplaySpec spec = want;
    spec.layout.bits_per_pixel = t->bits_per_pixel_;
    spec.layout.bit_order = BitOrder::kMsbFirst;
    spec.layout.pitch_bytes = 0;
    t->spec_ = std::move(spec);
  }
  validate(t->spec_);
  return t;
}

HidapiTransport::~HidapiTransport() = default;

std::vector<HidDisplayListing> list_hid_displays() {
  std::vector<HidDisplayListing> out;
  for (const HidDeviceInfo& info : list_hid_devices()) {
    HidDisplayListing l;
    l.device = info;
    try {
      std::unique_ptr<UsbHidInterface> usb = UsbHidInterface::open(info.path, /*detach_kernel_driver=*/false);
      if (usb->kernel_driver_bound()) {
        l.note = "held by a kernel driver, not probed (--to hid:" + info.path + " detaches it)";
      } else {
        const std::vector<uint8_t> bytes = usb->read_report_descriptor();
        if (!has_aux_display_collection(parse(bytes.data(), bytes.size()))) {
          l.note = "not a bitmapped display (no HID Auxiliary Display collection)";
        } else {
          const auto t = HidapiTransport::open_interface(info.path, std::move(usb), bytes, {});
          l.is_display = true;
          l.width = t->display().width;
          l.height = t->display().height;
          l.bits_per_pixel = t->bits_per_pixel();
          l.blit_capacity = t->blit_capacity();
          l.brightness = t->has_brightness();
        }
      }
    } catch (const Error& e) {
      l.note = std::string("cannot be used: ") + e.what();
    }
    out.push_back(std::move(l));
  }
  return out;
}

void HidapiTransport::read_attributes() {
  const std::string where = "HID device " + path_ + ": ";
  // The constants may be spread over several feature reports; read each once.
  std::set<uint8_t> ids = {layout_.size_x.report_id, layout_.size_y.report_id, layout_.bit_depth.report_id};
  if (layout_.max_blit_size) ids.insert(layout_.max_blit_size->report_id);
  std::vector<std::vector<uint8_t>> replies(256);
  for (uint8_t id : ids) {
    const FieldRef& any = id == layout_.size_x.report_id ? layout_.size_x
                          : id == layout_.size_y.report_id ? layout_.size_y
                          : id == layout_.bit_depth.report_id ? layout_.bit_depth
                                                              : *layout_.max_blit_size;
    std::vector<uint8_t> buf(1 + any.report_bytes, 0);
    buf[0] = id;
    const auto t0 = std::chrono::steady_clock::now();
    const int n = hid_get_feature_report(device_->hid, buf.data(), buf.size());
    if (n != static_cast<int>(buf.size())) {
      const Status s = failure("GET_REPORT(Feature " + std::to_string(id) + ")", n, buf.size(), ms_since(t0));
      throw Error(s.code, where + s.detail);
    }
    if (layout_.uses_report_ids && buf[0] != id) {
      throw Error(ErrorCode::kProtocol, where + "feature report " + std::to_string(id) + " came back as report " +
                                            std::to_string(buf[0]) + "; the device answers the wrong report");
    }
    replies[id] = std::move(buf);
  }
  auto value = [&](const FieldRef& f) {
    const auto& r = replies[f.report_id];
    return read_bits(r.data() + 1, r.size() - 1, f.bit_offset, f.bits);
  };
  // Coordinates must be expressible in the Blit Rectangle fields.
  const uint64_t x_room = std::min<uint64_t>(uint64_t{1} << std::min<uint32_t>(layout_.x2.bits, 32),
                                             static_cast<uint64_t>(std::max<int64_t>(layout_.x2.logical_maximum, 0)) + 1);
  const uint64_t y_room = std::min<uint64_t>(uint64_t{1} << std::min<uint32_t>(layout_.y2.bits, 32),
                                             static_cast<uint64_t>(std::max<int64_t>(layout_.y2.logical_maximum, 0)) + 1);
  const uint32_t width = value(layout_.size_x), height = value(layout_.size_y), depth = value(layout_.bit_depth);
  auto bad = [&](const std::string& what) {
    throw Error(ErrorCode::kProtocol, where + what + "; the device reports impossible attributes");
  };
  if (width == 0 || width > static_cast<uint32_t>(kMaxFrameWidth)) {
    bad("Bitmap Size X " + std::to_string(width) + " is outside 1.." + std::to_string(kMaxFrameWidth));
  }
  if (height == 0 || height > static_cast<uint32_t>(kMaxFrameHeight)) {
    bad("Bitmap Size Y " + std::to_string(height) + " is outside 1.." + std::to_string(kMaxFrameHeight));
  }
  if (width > x_room || height > y_room) {
    bad("a " + std::to_string(width) + "x" + std::to_string(height) +
        " bitmap does not fit the Blit Rectangle fields (at most " + std::to_string(x_room) + "x" +
        std::to_string(y_room) + ")");
  }
  if (!protocol::is_supported_bit_depth(depth)) {
    throw Error(ErrorCode::kUnsupported, where + "Bit Depth Format " + std::to_string(depth) +
                                             " is not one phosphor drives (1, 2, 4 or 8 bits per pixel)");
  }
  blit_capacity_ = layout_.blit_data_capacity;
  if (layout_.max_blit_size) {
    const uint32_t max_blit = value(*layout_.max_blit_size);
    if (max_blit == 0) bad("Max Blit Size is 0");
    blit_capacity_ = std::min<size_t>(blit_capacity_, max_blit);
  }
  bits_per_pixel_ = static_cast<int>(depth);
  spec_ = DisplaySpec{};
  spec_.name = "hid:" + path_;
  spec_.description = "HID Auxiliary Display";
  spec_.width = static_cast<int>(width);
  spec_.height = static_cast<int>(height);
  spec_.levels = LevelTable::linear(1 << bits_per_pixel_);
  spec_.storage = StorageMode::kLevelNumber;
  spec_.layout = FramebufferLayout{bits_per_pixel_, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
}

Status HidapiTransport::failure(const std::string& what, int result, size_t expected, double elapsed_ms) {
  const std::string hidapi_text = " (hidapi: \"" + utf8(hid_error(device_->hid)) + "\")";
  if (result >= 0) {
    return {ErrorCode::kIo, "short transfer: " + what + " moved " + std::to_string(result) + " of " +
                                std::to_string(expected) + " bytes"};
  }
  if (!device_->usb->attached()) {
    return {ErrorCode::kNoDevice, what + " failed: the device was disconnected; reconnect it and push again" +
                                      hidapi_text};
  }
  if (elapsed_ms >= 0.9 * kHidapiTimeoutMs) {
    return {ErrorCode::kTimeout, what + " got no answer within hidapi's " +
                                     std::to_string(static_cast<int>(kHidapiTimeoutMs)) + " ms" + hidapi_text};
  }
  return {ErrorCode::kIo, what + " was refused: the device stalled it or the transfer failed (hidapi-libusb 0.13 "
                              "reports only -1, so the two cannot be told apart)" + hidapi_text};
}

Status HidapiTransport::push(const LevelFrame& frame, const Rect& damage) {
  ++stats_.pushes;
  if (frame.width() != spec_.width || frame.height() != spec_.height || frame.channels() != 1) {
    return {ErrorCode::kInvalidInput, "frame is " + std::to_string(frame.width()) + "x" +
                                          std::to_string(frame.height()) + " but " + name() + " is " +
                                          std::to_string(spec_.width) + "x" + std::to_string(spec_.height)};
  }
  for (uint8_t v : frame.samples()) {
    if (v >= spec_.level_count()) {
      return {ErrorCode::kInvalidInput, "frame holds level " + std::to_string(v) + " but " + name() + " has " +
                                            std::to_string(spec_.level_count()) + " levels"};
    }
  }
  Rect area = damage;
  if (resend_all_) area = Rect{0, 0, spec_.width, spec_.height};
  // Clip the caller's rectangle to the bitmap.
  const int x0 = std::max(area.x, 0), y0 = std::max(area.y, 0);
  const int x1 = std::min(area.x + area.width, spec_.width), y1 = std::min(area.y + area.height, spec_.height);
  area = Rect{x0, y0, x1 - x0, y1 - y0};
  if (area.empty()) return Status::Ok();

  const LevelFrame* values = &frame;
  LevelFrame stored;
  if (spec_.storage != StorageMode::kLevelNumber) {
    stored = frame;
    for (auto& v : stored.samples()) v = static_cast<uint8_t>(stored_value(spec_, v));
    values = &stored;
  }
  const std::vector<Rect> blits = plan_blits(area, bits_per_pixel_, blit_capacity_);
  for (size_t i = 0; i < blits.size(); ++i) {
    const std::vector<uint8_t> report = build_blit_report(layout_, *values, blits[i], bits_per_pixel_);
    const auto t0 = std::chrono::steady_clock::now();
    const int n = hid_write(device_->hid, report.data(), report.size());
    if (n != static_cast<int>(report.size())) {
      resend_all_ = true;
      Status s = failure("Blit Report " + std::to_string(i + 1) + " of " + std::to_string(blits.size()), n,
                         report.size(), ms_since(t0));
      s.detail = name() + ": " + s.detail;
      return s;
    }
    ++stats_.reports;
    stats_.bytes += report.size();
    stats_.pixels += static_cast<uint64_t>(blits[i].width) * blits[i].height;
  }
  resend_all_ = false;
  return Status::Ok();
}

Status HidapiTransport::set_brightness(double percent) {
  if (!layout_.brightness) return {ErrorCode::kUnsupported, name() + " offers no Display Brightness"};
  if (!(percent >= 0 && percent <= 100)) {
    return {ErrorCode::kInvalidInput, "brightness " + std::to_string(percent) + "% is outside 0..100"};
  }
  const FieldRef& f = *layout_.brightness;
  // Read-modify-write: the brightness may share its feature report with other fields.
  std::vector<uint8_t> buf(1 + f.report_bytes, 0);
  buf[0] = f.report_id;
  auto t0 = std::chrono::steady_clock::now();
  int n = hid_get_feature_report(device_->hid, buf.data(), buf.size());
  if (n != static_cast<int>(buf.size())) {
    Status s = failure("GET_REPORT(Feature " + std::to_string(f.report_id) + ")", n, buf.size(), ms_since(t0));
    s.detail = name() + ": " + s.detail;
    return s;
  }
  buf[0] = f.report_id;
  const double span = static_cast<double>(f.logical_maximum - f.logical_minimum);
  const auto value = static_cast<int64_t>(std::llround(static_cast<double>(f.logical_minimum) + span * percent / 100));
  write_bits(buf.data() + 1, buf.size() - 1, f.bit_offset, f.bits, static_cast<uint32_t>(value));
  t0 = std::chrono::steady_clock::now();
  n = hid_send_feature_report(device_->hid, buf.data(), buf.size());
  if (n != static_cast<int>(buf.size())) {
    Status s = failure("SET_REPORT(Feature " + std::to_string(f.report_id) + ")", n, buf.size(), ms_since(t0));
    s.detail = name() + ": " + s.detail;
    return s;
  }
  return Status::Ok();
}

}  // namespace phosphor::hid
