#include "driver/usb/gud_host.h"

#include <lz4.h>

#include <algorithm>
#include <cstdio>

#include "driver/limits.h"
#include "driver/protocol/gud_pixels.h"
#include "driver/usb/gud_status.h"

namespace phosphor::usb {

namespace {

std::string request_text(uint8_t request) { return std::string(gud::request_name(request)); }

Status protocol_error(const UsbLink& link, const std::string& what) {
  return {ErrorCode::kProtocol, link.describe() + ": " + what};
}

bool known_property(uint16_t id) {
  return (id >= gud::kPropTvLeftMargin && id <= gud::kPropBacklightBrightness) || id == gud::kPropRotation;
}

}  // namespace

bool GudDeviceInfo::offers(uint8_t format) const {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

const gud::DisplayMode& GudDeviceInfo::mode() const {
  const std::vector<gud::DisplayMode>& modes = connectors.front().modes;
  for (const auto& m : modes) {
    if (m.flags & gud::kModeFlagPreferred) return m;
  }
  return modes.front();
}

// ---- layered transfer helpers --------------------------------------------------------------

Status GudHost::after_failure(uint8_t request, const Status& failed) {
  // Only a stall carries a device status; a timeout or an unplug is already the answer.
  if (failed.code != ErrorCode::kPipe) return failed;
  uint8_t status = 0;
  size_t got = 0;
  Status s = link_.control_in(gud::kRequestTypeIn, gud::kReqGetStatus, 0, interface_,
                              std::span<uint8_t>(&status, 1), got, timeouts_.control_ms);
  if (!s.ok()) return {s.code, "GET_STATUS after a stalled " + request_text(request) + ": " + s.detail};
  if (got != 1) return protocol_error(link_, "GET_STATUS reply of " + std::to_string(got) + " bytes, expected 1");
  return gud_status_error(status, request, link_.describe());
}

Status GudHost::transfer_in(uint8_t request, uint16_t value, std::span<uint8_t> buffer, size_t& received) {
  Status s = link_.control_in(gud::kRequestTypeIn, request, value, interface_, buffer, received,
                              timeouts_.control_ms);
  if (!s.ok()) return after_failure(request, s);
  return s;
}

Status GudHost::transfer_out(uint8_t request, uint16_t value, std::span<const uint8_t> data) {
  Status s = link_.control_out(gud::kRequestTypeOut, request, value, interface_, data, timeouts_.control_ms);
  if (!s.ok()) return after_failure(request, s);
  if (!status_on_set_) return s;
  // STATUS_ON_SET: the device cannot stall after the data stage, so every SET is
  // followed by GET_STATUS (gud_usb_transfer()).
  uint8_t status = 0;
  size_t got = 0;
  s = link_.control_in(gud::kRequestTypeIn, gud::kReqGetStatus, 0, interface_,
                       std::span<uint8_t>(&status, 1), got, timeouts_.control_ms);
  if (!s.ok()) return {s.code, "GET_STATUS after " + request_text(request) + ": " + s.detail};
  if (got != 1) return protocol_error(link_, "GET_STATUS reply of " + std::to_string(got) + " bytes, expected 1");
  if (status != gud::kStatusOk) return gud_status_error(status, request, link_.describe());
  return Status::Ok();
}

Status GudHost::get(uint8_t request, uint16_t value, std::span<uint8_t> buffer, size_t& received) {
  Status s = transfer_in(request, value, buffer, received);
  if (s.ok() && received > buffer.size()) {
    return {ErrorCode::kOverflow, link_.describe() + ": " + request_text(request) + " returned more than asked"};
  }
  return s;
}

Status GudHost::set(uint8_t request, uint16_t value, std::span<const uint8_t> data) {
  return transfer_out(request, value, data);
}

Status GudHost::set_u8(uint8_t request, uint8_t value) {
  return transfer_out(request, 0, std::span<const uint8_t>(&value, 1));
}

// ---- probe --------------------------------------------------------------------------------

Status GudHost::read_descriptor(uint8_t interface, gud::DisplayDescriptor& out) {
  interface_ = interface;
  std::vector<uint8_t> buf(gud::DisplayDescriptor::kSize);
  size_t got = 0;
  if (Status s = get(gud::kReqGetDescriptor, 0, buf, got); !s.ok()) return s;
  auto d = gud::DisplayDescriptor::parse(std::span<const uint8_t>(buf.data(), got));
  if (!d) {
    return protocol_error(link_, "display descriptor of " + std::to_string(got) + " bytes, expected " +
                                     std::to_string(gud::DisplayDescriptor::kSize));
  }
  if (d->magic != gud::kDisplayMagic) {
    char m[16];
    std::snprintf(m, sizeof m, "0x%08x", d->magic);
    return {ErrorCode::kNotFound, link_.describe() + " interface " + std::to_string(interface) +
                                      " is not a GUD display (descriptor magic " + m + ")"};
  }
  if (d->version == 0 || d->version > gud::kProtocolVersion) {
    return {ErrorCode::kUnsupported, link_.describe() + " speaks GUD version " + std::to_string(d->version) +
                                         "; phosphor speaks version 1"};
  }
  if (d->max_width == 0 || d->max_height == 0 || d->min_width > d->max_width ||
      d->min_height > d->max_height) {
    return protocol_error(link_, "display descriptor size range " + std::to_string(d->min_width) + ".." +
                                     std::to_string(d->max_width) + " x " + std::to_string(d->min_height) +
                                     ".." + std::to_string(d->max_height) + " is empty");
  }
  if ((d->flags & gud::kDisplayFlagFullUpdate) && (d->compression & gud::kCompressionLz4)) {
    return protocol_error(link_, "descriptor sets FULL_UPDATE together with compression, which GUD forbids");
  }
  out = *d;
  return Status::Ok();
}

Status GudHost::read_connector(uint8_t index, const GudDeviceInfo& info, GudConnector& out) {
  const std::string which = "connector " + std::to_string(index);
  std::vector<uint8_t> buf(gud::kMaxProperties * gud::Property::kSize);
  size_t got = 0;
  if (Status s = get(gud::kReqGetConnectorProperties, index, buf, got); !s.ok()) return s;
  auto props = gud::parse_properties(std::span<const uint8_t>(buf.data(), got));
  if (!props) return protocol_error(link_, which + " properties reply of " + std::to_string(got) + " bytes is not a multiple of 10");
  for (const auto& p : *props) {
    if (known_property(p.prop) && p.prop != gud::kPropRotation) out.properties.push_back(p);
  }

  uint8_t status = 0;
  if (Status s = get(gud::kReqGetConnectorStatus, index, std::span<uint8_t>(&status, 1), got); !s.ok()) return s;
  if (got != 1) return protocol_error(link_, which + " status reply of " + std::to_string(got) + " bytes, expected 1");
  out.status = status & gud::kConnectorStatusMask;

  buf.assign(gud::kMaxModes * gud::DisplayMode::kSize, 0);
  if (Status s = get(gud::kReqGetConnectorModes, index, buf, got); !s.ok()) return s;
  auto modes = gud::parse_modes(std::span<const uint8_t>(buf.data(), got));
  if (!modes) return protocol_error(link_, which + " modes reply of " + std::to_string(got) + " bytes is not a multiple of 24");
  if (modes->empty()) {
    return {ErrorCode::kUnsupported, link_.describe() + " " + which +
                                         " describes its modes only through EDID, which phosphor does not read"};
  }
  for (const auto& m : *modes) {
    // A mode outside the descriptor's range, or past phosphor's frame bounds, is skipped
    // (the kernel drops invalid modes the same way).
    if (m.hdisplay == 0 || m.vdisplay == 0 || m.hdisplay < info.descriptor.min_width ||
        m.hdisplay > info.descriptor.max_width || m.vdisplay < info.descriptor.min_height ||
        m.vdisplay > info.descriptor.max_height || m.hdisplay > kMaxFrameWidth || m.vdisplay > kMaxFrameHeight) {
      continue;
    }
    out.modes.push_back(m);
  }
  if (out.modes.empty()) {
    return protocol_error(link_, which + " offers " + std::to_string(modes->size()) +
                                     " mode(s), none inside the descriptor's size range");
  }
  return Status::Ok();
}

Status GudHost::probe(GudDeviceInfo& info) {
  info = GudDeviceInfo{};
  Status last = {ErrorCode::kNotFound, link_.describe() + " has no vendor-class interface with a bulk OUT endpoint"};
  bool found = false;
  for (const InterfaceInfo& itf : link_.interfaces()) {
    if (itf.interface_class != gud::kInterfaceClass) continue;
    auto ep = std::find_if(itf.endpoints.begin(), itf.endpoints.end(),
                           [](const EndpointInfo& e) { return e.is_bulk_out(); });
    if (ep == itf.endpoints.end()) continue;
    if (Status s = link_.claim(itf.number); !s.ok()) return s;
    status_on_set_ = false;
    Status s = read_descriptor(itf.number, info.descriptor);
    if (!s.ok()) {
      last = s;
      if (s.code == ErrorCode::kNotFound || s.code == ErrorCode::kPipe || s.code == ErrorCode::kUnsupported) continue;
      return s;
    }
    info.interface = itf.number;
    info.bulk_endpoint = ep->address;
    found = true;
    break;
  }
  if (!found) return last;

  const gud::DisplayDescriptor& d = info.descriptor;
  info.status_on_set = (d.flags & gud::kDisplayFlagStatusOnSet) != 0;
  info.full_update = (d.flags & gud::kDisplayFlagFullUpdate) != 0;
  info.lz4 = (d.compression & gud::kCompressionLz4) != 0;
  status_on_set_ = info.status_on_set;

  std::vector<uint8_t> buf(gud::kMaxFormats);
  size_t got = 0;
  if (Status s = get(gud::kReqGetFormats, 0, buf, got); !s.ok()) return s;
  for (size_t i = 0; i < got; ++i) {
    const uint8_t f = buf[i];
    if (gud::format_name(f).empty()) {
      info.unknown_formats.push_back(f);  // a private or future code: skipped, as Linux does
    } else if (!info.offers(f)) {
      info.formats.push_back(f);
    }
  }
  if (info.formats.empty()) return protocol_error(link_, "GET_FORMATS offers no pixel format GUD defines");

  buf.assign(gud::kMaxProperties * gud::Property::kSize, 0);
  if (Status s = get(gud::kReqGetProperties, 0, buf, got); !s.ok()) return s;
  auto props = gud::parse_properties(std::span<const uint8_t>(buf.data(), got));
  if (!props) return protocol_error(link_, "GET_PROPERTIES reply of " + std::to_string(got) + " bytes is not a multiple of 10");
  for (const auto& p : *props) {
    if (p.prop == gud::kPropRotation) info.plane_properties.push_back(p);
  }

  buf.assign(gud::kMaxConnectors * gud::ConnectorDescriptor::kSize, 0);
  if (Status s = get(gud::kReqGetConnectors, 0, buf, got); !s.ok()) return s;
  auto connectors = gud::parse_connectors(std::span<const uint8_t>(buf.data(), got));
  if (!connectors) return protocol_error(link_, "GET_CONNECTORS reply of " + std::to_string(got) + " bytes is not a multiple of 5");
  if (connectors->empty()) return protocol_error(link_, "the device has no connectors");
  for (size_t i = 0; i < connectors->size(); ++i) {
    GudConnector c;
    c.descriptor = (*connectors)[i];
    if (c.descriptor.connector_type > gud::kConnectorHdmi) c.descriptor.connector_type = gud::kConnectorPanel;
    if (i == 0) {
      // phosphor drives connector 0; the others are described but not read.
      if (Status s = read_connector(0, info, c); !s.ok()) return s;
    }
    info.connectors.push_back(std::move(c));
  }

  // The transfer buffer: the device's figure, or the largest frame it can take, never more
  // than 64 MiB whatever a device claims.
  uint64_t size = d.max_buffer_size;
  if (size == 0) {
    for (uint8_t f : info.formats) {
      size = std::max<uint64_t>(size, uint64_t{gud::format_pitch(f, d.max_width)} * d.max_height);
    }
  }
  info.buffer_size = static_cast<uint32_t>(std::min<uint64_t>(size, gud::kMaxBufferSizeCap));
  if (info.buffer_size == 0) return protocol_error(link_, "the device's transfer buffer is 0 bytes");
  return Status::Ok();
}

// ---- modeset ------------------------------------------------------------------------------

Status GudHost::enable(const GudDeviceInfo& info, uint8_t format) {
  gud::State state;
  state.mode = info.mode();
  state.format = format;
  state.connector = 0;
  state.properties = info.connectors.front().properties;
  for (gud::Property p : info.plane_properties) {
    if (p.prop == gud::kPropRotation) p.val = gud::kRotation0;
    state.properties.push_back(p);
  }
  const std::vector<uint8_t> bytes = gud::serialize(state);
  if (Status s = set(gud::kReqSetStateCheck, 0, bytes); !s.ok()) return s;
  if (Status s = set_u8(gud::kReqSetControllerEnable, 1); !s.ok()) return s;
  if (Status s = set(gud::kReqSetStateCommit, 0, {}); !s.ok()) return s;
  return set_u8(gud::kReqSetDisplayEnable, 1);
}

Status GudHost::disable() {
  if (Status s = set_u8(gud::kReqSetDisplayEnable, 0); !s.ok()) return s;
  return set_u8(gud::kReqSetControllerEnable, 0);
}

// ---- flush --------------------------------------------------------------------------------

Status GudHost::flush(const GudDeviceInfo& info, uint8_t format, const LevelFrame& frame,
                      const std::vector<int>& levels, Rect rect, bool resend_set_buffer, FlushStats& stats) {
  if (info.full_update) rect = {0, 0, frame.width(), frame.height()};
  // Pixels that share a byte go together: align x down to the format's block (R1: 8).
  const int block = gud::format_block_width(format);
  const int x1 = rect.x / block * block;
  rect.width += rect.x - x1;
  rect.x = x1;
  const size_t pitch = gud::format_pitch(format, static_cast<uint32_t>(rect.width));
  const size_t lines_per_strip = std::min<size_t>(static_cast<size_t>(rect.height), info.buffer_size / pitch);
  if (lines_per_strip == 0) {
    return {ErrorCode::kLimit, link_.describe() + ": the device buffer (" + std::to_string(info.buffer_size) +
                                   " bytes) is smaller than one row (" + std::to_string(pitch) + " bytes)"};
  }
  const bool compress = info.lz4 && !info.full_update;
  for (int y = rect.y; y < rect.y + rect.height; y += static_cast<int>(lines_per_strip)) {
    const Rect strip{rect.x, y, rect.width, std::min(static_cast<int>(lines_per_strip), rect.y + rect.height - y)};
    const std::vector<uint8_t> pixels = gud::pack_rect(frame, levels, strip, format);
    gud::SetBuffer sb;
    sb.x = static_cast<uint32_t>(strip.x);
    sb.y = static_cast<uint32_t>(strip.y);
    sb.width = static_cast<uint32_t>(strip.width);
    sb.height = static_cast<uint32_t>(strip.height);
    sb.length = static_cast<uint32_t>(pixels.size());
    std::span<const uint8_t> payload(pixels);
    if (compress) {
      compress_buffer_.resize(pixels.size());
      // Plain LZ4 block, no frame header; sent raw unless it shrinks (gud_prep_flush()).
      const int n = LZ4_compress_default(reinterpret_cast<const char*>(pixels.data()),
                                         reinterpret_cast<char*>(compress_buffer_.data()),
                                         static_cast<int>(pixels.size()), static_cast<int>(pixels.size()));
      if (n > 0 && static_cast<size_t>(n) < pixels.size()) {
        sb.compression = gud::kCompressionLz4;
        sb.compressed_length = static_cast<uint32_t>(n);
        payload = std::span<const uint8_t>(compress_buffer_.data(), static_cast<size_t>(n));
        ++stats.lz4_strips;
      }
    }
    if (!info.full_update || resend_set_buffer) {
      const std::vector<uint8_t> req = gud::serialize(sb);
      if (Status s = set(gud::kReqSetBuffer, 0, req); !s.ok()) return s;
      ++stats.set_buffers;
    }
    size_t sent = 0;
    Status s = link_.bulk_out(info.bulk_endpoint, payload, sent, timeouts_.bulk_ms);
    if (!s.ok()) return s;
    if (sent != payload.size()) {
      return {ErrorCode::kIo, link_.describe() + ": short bulk transfer, the device took " + std::to_string(sent) +
                                  " of " + std::to_string(payload.size()) + " bytes"};
    }
    ++stats.strips;
    stats.wire_bytes += pixels.size();
    stats.bulk_bytes += payload.size();
  }
  return Status::Ok();
}

}  // namespace phosphor::usb
