#include "driver/usb/gud_transport.h"

#include <algorithm>
#include <cstdio>

#include "driver/protocol/gud_pixels.h"

namespace phosphor::usb {

Rect union_rect(const Rect& a, const Rect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width), y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}

namespace {

Rect clamp_to(const Rect& r, int width, int height) {
  const int x0 = std::clamp(r.x, 0, width), y0 = std::clamp(r.y, 0, height);
  const int x1 = std::clamp(r.x + std::max(r.width, 0), 0, width);
  const int y1 = std::clamp(r.y + std::max(r.height, 0), 0, height);
  return {x0, y0, x1 - x0, y1 - y0};
}

// Errors after which the same flush is not tried again at once (gud_flush_work() does not
// retry -ENODEV, -ECONNRESET, -ESHUTDOWN, -EPROTO).
bool retryable(ErrorCode code) {
  return code != ErrorCode::kNoDevice && code != ErrorCode::kProtocol && code != ErrorCode::kOverflow &&
         code != ErrorCode::kLimit && code != ErrorCode::kInvalidInput && code != ErrorCode::kInternal;
}

std::string id_text(const DeviceIdentity& id) {
  char b[16];
  std::snprintf(b, sizeof b, "%04x:%04x", id.vendor_id, id.product_id);
  return b;
}

}  // namespace

GudTransport::GudTransport(LinkOpener opener, GudTransportOptions options)
    : opener_(std::move(opener)), options_(std::move(options)) {
  name_ = options_.name.empty() ? options_.scheme : options_.name;
}

GudTransport::~GudTransport() {
  if (host_ && link_) host_->disable();  // best effort: the display goes dark as on unplug
}

std::string GudTransport::name() const { return name_; }

void GudTransport::drop_link() {
  host_.reset();
  link_.reset();
}

namespace {

std::string offered_formats(const GudDeviceInfo& info) {
  std::string offered;
  for (uint8_t f : info.formats) offered += (offered.empty() ? "" : ", ") + std::string(gud::format_name(f));
  return offered;
}

// The narrowest colour format the device offers whose r, g, b fields each hold every level
// of the display's component (so the frame arrives exactly); the device's order breaks ties.
Status choose_colour_format(const GudDeviceInfo& info, const DisplaySpec& spec, uint8_t& format) {
  int best_bpp = 0;
  for (uint8_t f : info.formats) {
    const auto fields = gud::colour_fields(f);
    if (!fields) continue;
    bool holds = true;
    for (int c = 0; c < 3; ++c) holds = holds && (1 << fields->bits[c]) >= spec.components[c].levels.levels();
    const int bpp = gud::format_bits_per_pixel(f);
    if (holds && (best_bpp == 0 || bpp < best_bpp)) {
      best_bpp = bpp;
      format = f;
    }
  }
  if (best_bpp) return Status::Ok();
  std::string need;
  for (const ColourComponent& c : spec.components) {
    need += (need.empty() ? "" : "/") + std::to_string(c.levels.levels());
  }
  return {ErrorCode::kUnsupported, "the device offers " + offered_formats(info) + "; colour display '" + spec.name +
                                       "' with " + need + " levels (r/g/b) needs a colour format whose fields hold "
                                       "them (XRGB1111, RGB332, RGB565, RGB888, XRGB8888 or ARGB8888, as wide as "
                                       "needed)"};
}

// A device that describes itself with colour formats only: a colour display with the
// levels of its widest offered format, sRGB-coded as such panels take their codes.
void colour_display_of(const GudDeviceInfo& info, DisplaySpec& spec) {
  int best = -1;
  uint8_t widest = 0;
  for (uint8_t f : info.formats) {
    const auto fields = gud::colour_fields(f);
    if (fields && fields->bits[1] > best) {
      best = fields->bits[1];
      widest = f;
    }
  }
  const gud::ColourFields fields = *gud::colour_fields(widest);
  static const char* const kNames[3] = {"r", "g", "b"};
  int bits = 0;
  for (int c = 0; c < 3; ++c) {
    spec.components.push_back({kNames[c], LevelTable::srgb(1 << fields.bits[c]), fields.bits[c], fields.shift[c]});
    bits = std::max(bits, fields.shift[c] + fields.bits[c]);
  }
  spec.levels = finest_component_levels(spec.components);
  spec.layout = FramebufferLayout{bits <= 8 ? 8 : bits <= 16 ? 16 : 32, BitOrder::kLsbFirst, MemoryOrder::kRowMajor, 0};
  spec.theme = "colour";
}

}  // namespace

Status GudTransport::choose_format(const GudDeviceInfo& info, uint8_t& format, DisplaySpec& spec) const {
  const gud::DisplayMode& mode = info.mode();
  if (options_.display) {
    spec = *options_.display;
    if (spec.width != mode.hdisplay || spec.height != mode.vdisplay) {
      return {ErrorCode::kInvalidInput, "display '" + spec.name + "' is " + std::to_string(spec.width) + "x" +
                                            std::to_string(spec.height) + " but the device's mode is " +
                                            std::to_string(mode.hdisplay) + "x" + std::to_string(mode.vdisplay) +
                                            "; pick the preset that matches the device (phosphor list devices)"};
    }
  } else {
    spec = DisplaySpec{};
    spec.width = mode.hdisplay;
    spec.height = mode.vdisplay;
    const bool bilevel = info.offers(gud::kFormatR1) && !info.offers(gud::kFormatR8);
    spec.levels = LevelTable::linear(bilevel ? 2 : 256);
    spec.storage = StorageMode::kLevelNumber;
    spec.layout = FramebufferLayout{bilevel ? 1 : 8, BitOrder::kMsbFirst, MemoryOrder::kRowMajor, 0};
    const bool grey = info.offers(gud::kFormatR1) || info.offers(gud::kFormatR8);
    if (!grey && std::any_of(info.formats.begin(), info.formats.end(), gud::is_colour_format)) {
      colour_display_of(info, spec);
    }
    spec.name = options_.scheme + ":" + std::to_string(spec.width) + "x" + std::to_string(spec.height);
    spec.description = "GUD display as it describes itself";
  }
  if (spec.is_colour()) return choose_colour_format(info, spec, format);
  const int levels = spec.level_count();
  if (levels == 2 && info.offers(gud::kFormatR1)) {
    format = gud::kFormatR1;
  } else if (info.offers(gud::kFormatR8)) {
    format = gud::kFormatR8;  // 3..256 levels; four-level displays too (GUD has no 2-bit grey)
  } else {
    return {ErrorCode::kUnsupported, "the device offers " + offered_formats(info) + "; display '" + spec.name +
                                         "' with " + std::to_string(levels) + " levels needs " +
                                         (levels == 2 ? "R1 or R8" : "R8") +
                                         " (a grey display is sent as grey; pick a colour preset for a colour device)"};
  }
  return Status::Ok();
}

Status GudTransport::connect_one(std::unique_ptr<UsbLink> link) {
  auto host = std::make_unique<GudHost>(*link, options_.timeouts);
  GudDeviceInfo info;
  if (Status s = host->probe(info); !s.ok()) return s;
  if (!options_.allow_lz4) info.lz4 = false;
  uint8_t format = 0;
  DisplaySpec spec;
  if (Status s = choose_format(info, format, spec); !s.ok()) return s;
  if (Status s = host->enable(info, format); !s.ok()) return s;

  name_ = options_.name.empty() ? options_.scheme + ":" + id_text(link->identity()) : options_.name;
  if (ever_connected_) {
    ++stats_.reconnects;
    needs_replay_ = true;
    if (latest_ && (latest_->width() != spec.width || latest_->height() != spec.height ||
                    latest_->channels() != spec.channels())) {
      latest_.reset();
    }
  }
  ever_connected_ = true;
  info_ = std::move(info);
  format_ = format;
  display_ = std::move(spec);
  prev_flush_failed_ = false;
  link_ = std::move(link);
  host_ = std::move(host);
  return Status::Ok();
}

Status GudTransport::connect() {
  drop_link();
  std::vector<std::unique_ptr<UsbLink>> candidates;
  if (Status s = opener_(candidates); !s.ok()) return s;
  Status first = Status::Ok();
  for (auto& link : candidates) {
    const std::string where = link->describe();
    Status s = connect_one(std::move(link));
    if (s.ok()) return s;
    // A permission problem is the most useful thing to tell; otherwise the first failure.
    if (first.ok() || (s.code == ErrorCode::kAccess && first.code != ErrorCode::kAccess)) first = s;
  }
  if (!first.ok()) return first;
  return {ErrorCode::kNotFound,
          "no GUD display found (looked for a vendor-class interface with the GUD magic on the devices "
          "matching the VID:PID list; see 'phosphor list devices')"};
}

Status GudTransport::push(const LevelFrame& frame, const Rect& damage) {
  ++stats_.pushes;
  if (!link_) {
    Status s = connect();
    if (!s.ok()) {
      ++stats_.failed;
      if (ever_connected_) {
        if (latest_ && latest_->width() == frame.width() && latest_->height() == frame.height()) latest_ = frame;
        s.detail += "; the latest frame is kept and replayed when the display is back";
      }
      return s;
    }
  }
  if (frame.width() != display_.width || frame.height() != display_.height) {
    ++stats_.failed;
    return {ErrorCode::kInvalidInput, "frame is " + std::to_string(frame.width()) + "x" +
                                          std::to_string(frame.height()) + " but " + name_ + " is " +
                                          std::to_string(display_.width) + "x" + std::to_string(display_.height)};
  }
  const Rect full{0, 0, frame.width(), frame.height()};
  Rect rect = clamp_to(damage, frame.width(), frame.height());
  const int channels = display_.channels();
  if (frame.channels() != channels) {
    ++stats_.failed;
    return {ErrorCode::kInvalidInput, "frame has " + std::to_string(frame.channels()) + " channel(s) but " + name_ +
                                          " takes " + std::to_string(channels) +
                                          (channels == 3 ? " (r, g, b)" : " (grey levels)")};
  }
  std::vector<int> levels;
  for (int c = 0; c < channels; ++c) levels.push_back(display_.channel_levels(c).levels());
  for (int y = rect.y; y < rect.y + rect.height; ++y) {
    const uint8_t* row = frame.row(y);
    for (int x = rect.x; x < rect.x + rect.width; ++x) {
      for (int c = 0; c < channels; ++c) {
        const int k = row[x * channels + c];
        if (k >= levels[c]) {
          ++stats_.failed;
          return {ErrorCode::kInvalidInput,
                  "pixel (" + std::to_string(x) + "," + std::to_string(y) + ") has " +
                      (channels == 3 ? display_.components[c].name + " " : std::string()) + "level " +
                      std::to_string(k) + " but " + name_ + " has " + std::to_string(levels[c]) + " levels"};
        }
      }
    }
  }
  latest_ = frame;
  if (needs_replay_) {
    rect = full;
    ++stats_.replays;
    needs_replay_ = false;
  }
  pending_ = union_rect(pending_.value_or(Rect{}), rect);
  if (pending_->empty()) {
    ++stats_.unchanged;
    return Status::Ok();  // nothing changed: nothing is sent
  }

  Status s = host_->flush(info_, format_, *latest_, levels, *pending_, prev_flush_failed_, stats_.flush);
  if (!s.ok() && retryable(s.code)) {
    ++stats_.retries;
    Status again = host_->flush(info_, format_, *latest_, levels, *pending_, true, stats_.flush);
    if (again.ok()) {
      s = again;
    } else {
      s.detail += "; retried once: " + again.to_string();
      s.code = again.code;
    }
  }
  if (s.ok()) {
    pending_.reset();
    prev_flush_failed_ = false;
    ++stats_.delivered;
    return s;
  }
  ++stats_.failed;
  prev_flush_failed_ = true;
  if (s.code == ErrorCode::kNoDevice) {
    drop_link();
    s.detail += "; the display was unplugged: the latest frame is kept and replayed when it is back";
  }
  return s;
}

}  // namespace phosphor::usb
