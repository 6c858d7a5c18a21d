#include "driver/protocol/gud.h"

namespace phosphor::gud {

namespace {

class Writer {
 public:
  explicit Writer(size_t reserve = 0) { out_.reserve(reserve); }
  Writer& u8(uint8_t v) {
    out_.push_back(v);
    return *this;
  }
  Writer& u16(uint16_t v) { return u8(v & 0xff).u8(static_cast<uint8_t>(v >> 8)); }
  Writer& u32(uint32_t v) { return u16(v & 0xffff).u16(static_cast<uint16_t>(v >> 16)); }
  Writer& u64(uint64_t v) { return u32(v & 0xffffffffu).u32(static_cast<uint32_t>(v >> 32)); }
  Writer& bytes(const std::vector<uint8_t>& b) {
    out_.insert(out_.end(), b.begin(), b.end());
    return *this;
  }
  std::vector<uint8_t> take() { return std::move(out_); }

 private:
  std::vector<uint8_t> out_;
};

// Reads little-endian fields from a span the caller has length-checked.
class Reader {
 public:
  explicit Reader(std::span<const uint8_t> b) : b_(b) {}
  uint8_t u8() { return b_[at_++]; }
  uint16_t u16() {
    const uint16_t lo = u8();
    return static_cast<uint16_t>(lo | (u8() << 8));
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    return lo | (static_cast<uint32_t>(u16()) << 16);
  }
  uint64_t u64() {
    const uint64_t lo = u32();
    return lo | (static_cast<uint64_t>(u32()) << 32);
  }

 private:
  std::span<const uint8_t> b_;
  size_t at_ = 0;
};

void write_mode(Writer& w, const DisplayMode& m) {
  w.u32(m.clock).u16(m.hdisplay).u16(m.hsync_start).u16(m.hsync_end).u16(m.htotal);
  w.u16(m.vdisplay).u16(m.vsync_start).u16(m.vsync_end).u16(m.vtotal).u32(m.flags);
}

DisplayMode read_mode(Reader& r) {
  DisplayMode m;
  m.clock = r.u32();
  m.hdisplay = r.u16();
  m.hsync_start = r.u16();
  m.hsync_end = r.u16();
  m.htotal = r.u16();
  m.vdisplay = r.u16();
  m.vsync_start = r.u16();
  m.vsync_end = r.u16();
  m.vtotal = r.u16();
  m.flags = r.u32();
  return m;
}

template <typename T, typename ReadOne>
std::optional<std::vector<T>> parse_array(std::span<const uint8_t> bytes, size_t element_size,
                                          size_t max_count, ReadOne read_one) {
  if (bytes.size() % element_size != 0 || bytes.size() / element_size > max_count) {
    return std::nullopt;
  }
  std::vector<T> out;
  out.reserve(bytes.size() / element_size);
  Reader r(bytes);
  for (size_t i = 0; i < bytes.size() / element_size; ++i) out.push_back(read_one(r));
  return out;
}

Property read_property(Reader& r) {
  Property p;
  p.prop = r.u16();
  p.val = r.u64();
  return p;
}

}  // namespace

std::string_view request_name(uint8_t request) {
  switch (request) {
    case kReqGetStatus: return "GET_STATUS";
    case kReqGetDescriptor: return "GET_DESCRIPTOR";
    case kReqGetFormats: return "GET_FORMATS";
    case kReqGetProperties: return "GET_PROPERTIES";
    case kReqGetConnectors: return "GET_CONNECTORS";
    case kReqGetConnectorProperties: return "GET_CONNECTOR_PROPERTIES";
    case kReqGetConnectorTvModeValues: return "GET_CONNECTOR_TV_MODE_VALUES";
    case kReqSetConnectorForceDetect: return "SET_CONNECTOR_FORCE_DETECT";
    case kReqGetConnectorStatus: return "GET_CONNECTOR_STATUS";
    case kReqGetConnectorModes: return "GET_CONNECTOR_MODES";
    case kReqGetConnectorEdid: return "GET_CONNECTOR_EDID";
    case kReqSetBuffer: return "SET_BUFFER";
    case kReqSetStateCheck: return "SET_STATE_CHECK";
    case kReqSetStateCommit: return "SET_STATE_COMMIT";
    case kReqSetControllerEnable: return "SET_CONTROLLER_ENABLE";
    case kReqSetDisplayEnable: return "SET_DISPLAY_ENABLE";
  }
  return "UNKNOWN_REQUEST";
}

std::string_view status_name(uint8_t status) {
  switch (status) {
    case kStatusOk: return "GUD_STATUS_OK";
    case kStatusBusy: return "GUD_STATUS_BUSY";
    case kStatusRequestNotSupported: return "GUD_STATUS_REQUEST_NOT_SUPPORTED";
    case kStatusProtocolError: return "GUD_STATUS_PROTOCOL_ERROR";
    case kStatusInvalidParameter: return "GUD_STATUS_INVALID_PARAMETER";
    case kStatusError: return "GUD_STATUS_ERROR";
  }
  return "GUD_STATUS_UNKNOWN";
}

std::string_view format_name(uint8_t format) {
  switch (format) {
    case kFormatR1: return "R1";
    case kFormatR8: return "R8";
    case kFormatXrgb1111: return "XRGB1111";
    case kFormatRgb332: return "RGB332";
    case kFormatRgb565: return "RGB565";
    case kFormatRgb888: return "RGB888";
    case kFormatXrgb8888: return "XRGB8888";
    case kFormatArgb8888: return "ARGB8888";
  }
  return "";
}

int format_bits_per_pixel(uint8_t format) {
  switch (format) {
    case kFormatR1: return 1;
    case kFormatXrgb1111: return 4;
    case kFormatR8:
    case kFormatRgb332: return 8;
    case kFormatRgb565: return 16;
    case kFormatRgb888: return 24;
    case kFormatXrgb8888:
    case kFormatArgb8888: return 32;
  }
  return 0;
}

size_t format_pitch(uint8_t format, uint32_t width) {
  return (static_cast<size_t>(width) * static_cast<size_t>(format_bits_per_pixel(format)) + 7) / 8;
}

int format_block_width(uint8_t format) {
  const int bpp = format_bits_per_pixel(format);
  return bpp > 0 && bpp < 8 ? 8 / bpp : 1;
}

std::vector<uint8_t> DisplayDescriptor::serialize() const {
  Writer w(kSize);
  w.u32(magic).u8(version).u32(flags).u8(compression).u32(max_buffer_size);
  w.u32(min_width).u32(max_width).u32(min_height).u32(max_height);
  return w.take();
}

std::optional<DisplayDescriptor> DisplayDescriptor::parse(std::span<const uint8_t> bytes) {
  if (bytes.size() != kSize) return std::nullopt;
  Reader r(bytes);
  DisplayDescriptor d;
  d.magic = r.u32();
  d.version = r.u8();
  d.flags = r.u32();
  d.compression = r.u8();
  d.max_buffer_size = r.u32();
  d.min_width = r.u32();
  d.max_width = r.u32();
  d.min_height = r.u32();
  d.max_height = r.u32();
  return d;
}

DisplayMode DisplayMode::native(uint16_t width, uint16_t height) {
  DisplayMode m;
  m.clock = 1;
  m.hdisplay = m.hsync_start = m.hsync_end = m.htotal = width;
  m.vdisplay = m.vsync_start = m.vsync_end = m.vtotal = height;
  m.flags = kModeFlagPreferred;
  return m;
}

std::vector<uint8_t> serialize(const Property& p) {
  Writer w(Property::kSize);
  w.u16(p.prop).u64(p.val);
  return w.take();
}

std::vector<uint8_t> serialize(const ConnectorDescriptor& c) {
  Writer w(ConnectorDescriptor::kSize);
  w.u8(c.connector_type).u32(c.flags);
  return w.take();
}

std::vector<uint8_t> serialize(const DisplayMode& m) {
  Writer w(DisplayMode::kSize);
  write_mode(w, m);
  return w.take();
}

std::vector<uint8_t> serialize(const SetBuffer& s) {
  Writer w(SetBuffer::kSize);
  w.u32(s.x).u32(s.y).u32(s.width).u32(s.height).u32(s.length).u8(s.compression);
  w.u32(s.compressed_length);
  return w.take();
}

std::vector<uint8_t> serialize(const State& s) {
  Writer w(State::kHeaderSize + s.properties.size() * Property::kSize);
  write_mode(w, s.mode);
  w.u8(s.format).u8(s.connector);
  for (const Property& p : s.properties) w.bytes(serialize(p));
  return w.take();
}

std::optional<std::vector<Property>> parse_properties(std::span<const uint8_t> bytes,
                                                      size_t max_count) {
  return parse_array<Property>(bytes, Property::kSize, max_count, read_property);
}

std::optional<std::vector<ConnectorDescriptor>> parse_connectors(std::span<const uint8_t> bytes,
                                                                 size_t max_count) {
  return parse_array<ConnectorDescriptor>(bytes, ConnectorDescriptor::kSize, max_count, [](Reader& r) {
    ConnectorDescriptor c;
    c.connector_type = r.u8();
    c.flags = r.u32();
    return c;
  });
}

std::optional<std::vector<DisplayMode>> parse_modes(std::span<const uint8_t> bytes, size_t max_count) {
  return parse_array<DisplayMode>(bytes, DisplayMode::kSize, max_count, read_mode);
}

std::optional<DisplayMode> parse_mode(std::span<const uint8_t> bytes) {
  if (bytes.size() != DisplayMode::kSize) return std::nullopt;
  Reader r(bytes);
  return read_mode(r);
}

std::optional<SetBuffer> parse_set_buffer(std::span<const uint8_t> bytes) {
  if (bytes.size() != SetBuffer::kSize) return std::nullopt;
  Reader r(bytes);
  SetBuffer s;
  s.x = r.u32();
  s.y = r.u32();
  s.width = r.u32();
  s.height = r.u32();
  s.length = r.u32();
  s.compression = r.u8();
  s.compressed_length = r.u32();
  return s;
}

std::optional<State> parse_state(std::span<const uint8_t> bytes) {
  if (bytes.size() < State::kHeaderSize) return std::nullopt;
  Reader r(bytes.first(State::kHeaderSize));
  State s;
  s.mode = read_mode(r);
  s.format = r.u8();
  s.connector = r.u8();
  auto props = parse_properties(bytes.subspan(State::kHeaderSize), 2 * kMaxProperties);
  if (!props) return std::nullopt;
  s.properties = std::move(*props);
  return s;
}

}  // namespace phosphor::gud
