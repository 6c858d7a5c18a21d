#include "fuzz/targets.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver/encode.h"
#include "driver/error.h"
#include "driver/hid/auxdisplay_layout.h"
#include "driver/hid/report_bits.h"
#include "driver/hid/report_descriptor.h"
#include "driver/protocol/gud.h"
#include "driver/usb/gud_transport.h"
#include "host/shade/mesh.h"
#include "host/shade/renderer.h"
#include "host/shade/scene_json.h"
#include "io/display_spec_json.h"
#include "io/image_io.h"

namespace phosphor::fuzz {

namespace {

// The image readers take a path (they are the edge where files enter), so an input is
// written to a per-process file in /dev/shm (memory) and read back by path.
std::string write_input(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/phosphor-fuzz-" + std::to_string(getpid()) + "." + extension;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("fuzz: cannot write the scratch file " + path);
  const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;
  std::fclose(f);
  if (!ok) throw std::runtime_error("fuzz: cannot write the scratch file " + path);
  return path;
}

bool linear_light_ok(const Frame<float>& f) {
  for (float v : f.samples()) {
    if (!std::isfinite(v) || v < 0.0f) return false;
  }
  return true;
}

// The format's own reader, then load_linear_image (decode to linear light, colour to grey,
// alpha composited) both as sRGB and as linear codes.
template <typename Reader>
bool image_input(const uint8_t* data, size_t size, const char* extension, Reader read) {
  const std::string path = write_input(data, size, extension);
  try {
    read(path);
  } catch (const Error&) {
  }
  for (bool linear : {false, true}) {
    try {
      const Frame<float> f = load_linear_image(path, linear, true);
      if (f.channels() != 1 || !linear_light_ok(f)) return false;
    } catch (const Error&) {
    }
  }
  return true;
}

}  // namespace

bool scene_json_input(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  shade::Scene scene;
  try {
    scene = shade::parse_scene(text, "fuzz.json");
  } catch (const Error&) {
    return true;
  }
  // Every scene the parser accepts must shade to finite, non-negative intensities (or be
  // refused by the renderer with a clear error).
  try {
    return linear_light_ok(shade::render(scene, 12, 9));
  } catch (const Error&) {
    return true;
  }
}

bool pfm_input(const uint8_t* data, size_t size) {
  return image_input(data, size, "pfm", [](const std::string& p) { read_pfm(p); });
}
bool pnm_input(const uint8_t* data, size_t size) {
  return image_input(data, size, "pgm", [](const std::string& p) { read_pnm(p); });
}
bool png_input(const uint8_t* data, size_t size) {
  return image_input(data, size, "png", [](const std::string& p) { read_png(p); });
}

bool display_spec_input(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  DisplaySpec spec;
  try {
    spec = parse_display_spec(text, "fuzz.json");
  } catch (const Error&) {
    return true;
  }
  try {
    validate(spec);
  } catch (const Error&) {
    return false;  // the parser accepted a spec the rest of phosphor refuses
  }
  // Small displays: every level through encode/decode must come back unchanged.
  if (static_cast<long>(spec.width) * spec.height > 65536) return true;
  const int channels = spec.channels();  // r, g, b of a colour display, each its own levels
  LevelFrame levels(spec.width, spec.height, channels);
  for (size_t i = 0; i < levels.samples().size(); ++i) {
    const int count = spec.channel_levels(static_cast<int>(i % channels)).levels();
    levels.samples()[i] = static_cast<uint8_t>((i * 7 + i / spec.width) % count);
  }
  return decode(spec, encode(spec, levels)) == levels;
}

bool obj_input(const uint8_t* data, size_t size) {
  const std::string path = write_input(data, size, "obj");
  try {
    shade::MeshObject object;
    object.path = path;
    const shade::Mesh mesh = shade::load_obj_mesh(object, "");
    if (mesh.indices.size() % 3 != 0 || mesh.normals.size() != mesh.positions.size()) return false;
    for (uint32_t i : mesh.indices) {
      if (i >= mesh.positions.size()) return false;
    }
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const auto& p = mesh.positions[i];
      const auto& n = mesh.normals[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
      if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
    }
  } catch (const Error&) {
  }
  return true;
}

bool hid_descriptor_input(const uint8_t* data, size_t size) {
  hid::ReportDescriptor descriptor;
  try {
    descriptor = hid::parse(data, size);
  } catch (const Error&) {
    return true;
  }
  hid::AuxDisplayLayout layout;
  try {
    layout = hid::find_aux_display_layout(descriptor);
  } catch (const Error&) {
    return true;
  }
  // The transport indexes reports with these fields unchecked: each must lie inside its
  // report (read_bits throws kInternal otherwise, which escapes as a finding).
  auto inside = [](const hid::FieldRef& f) {
    if (f.bits < 1 || f.bits > 32) return false;
    std::vector<uint8_t> payload(f.report_bytes, 0xa5);
    hid::read_bits(payload.data(), payload.size(), f.bit_offset, f.bits);
    return true;
  };
  bool ok = inside(layout.size_x) && inside(layout.size_y) && inside(layout.bit_depth) && inside(layout.x1) &&
            inside(layout.y1) && inside(layout.x2) && inside(layout.y2);
  if (layout.max_blit_size) ok = ok && inside(*layout.max_blit_size);
  if (layout.brightness) ok = ok && inside(*layout.brightness);
  return ok && layout.blit_data_offset + layout.blit_data_capacity <= layout.blit_report_bytes;
}

namespace {

// A device whose every answer comes from the fuzz input. Each control IN consumes a
// record [status, length (2 bytes, little-endian), bytes…]; each control OUT and bulk OUT
// consumes one status byte. Status bytes below 0xf0 mean success; 0xf0.. pick an error
// (stall, timeout, no device, …). An exhausted input times out, as a silent device does.
class FuzzLink : public usb::UsbLink {
 public:
  FuzzLink(const uint8_t* data, size_t size, size_t& pos) : data_(data), size_(size), pos_(pos) {
    identity_.vendor_id = 0x1d50;
    identity_.product_id = 0x614d;
  }
  std::string describe() const override { return "fuzz 1d50:614d"; }
  const usb::DeviceIdentity& identity() const override { return identity_; }
  std::vector<usb::InterfaceInfo> interfaces() const override {
    return {usb::InterfaceInfo{0, 0xff, {usb::EndpointInfo{0x03, 2, 64}}}};
  }
  Status claim(uint8_t) override { return {}; }
  Status control_in(uint8_t, uint8_t, uint16_t, uint16_t, std::span<uint8_t> buffer, size_t& received,
                    int) override {
    received = 0;
    const Status s = status();
    if (!s.ok()) return s;
    if (pos_ + 2 > size_) return {ErrorCode::kTimeout, "fuzz input exhausted"};
    const size_t length = data_[pos_] | (data_[pos_ + 1] << 8);
    pos_ += 2;
    const size_t n = std::min({length, buffer.size(), size_ - pos_});
    std::copy(data_ + pos_, data_ + pos_ + n, buffer.begin());
    pos_ += n;
    received = n;
    if (length > buffer.size()) return {ErrorCode::kOverflow, "device sent more than asked"};
    return {};
  }
  Status control_out(uint8_t, uint8_t, uint16_t, uint16_t, std::span<const uint8_t>, int) override {
    return status();
  }
  Status bulk_out(uint8_t, std::span<const uint8_t> data, size_t& sent, int) override {
    const Status s = status();
    sent = s.ok() ? data.size() : 0;
    return s;
  }

 private:
  Status status() {
    if (pos_ >= size_) return {ErrorCode::kTimeout, "fuzz input exhausted"};
    const uint8_t b = data_[pos_++];
    static constexpr ErrorCode kErrors[] = {ErrorCode::kPipe, ErrorCode::kTimeout, ErrorCode::kNoDevice,
                                            ErrorCode::kIo, ErrorCode::kBusy, ErrorCode::kOverflow,
                                            ErrorCode::kAccess, ErrorCode::kProtocol};
    if (b < 0xf0) return {};
    return {kErrors[(b - 0xf0) % std::size(kErrors)], "fuzzed failure"};
  }

  const uint8_t* data_;
  size_t size_;
  size_t& pos_;
  usb::DeviceIdentity identity_;
};

}  // namespace

bool gud_replies_input(const uint8_t* data, size_t size) {
  size_t pos = 0;
  int opened = 0;
  usb::LinkOpener opener = [&](std::vector<std::unique_ptr<usb::UsbLink>>& candidates) -> Status {
    if (++opened > 4 || pos >= size) return {};  // the device is gone for good
    candidates.push_back(std::make_unique<FuzzLink>(data, size, pos));
    return {};
  };
  usb::GudTransportOptions options;
  options.scheme = "fuzz";
  usb::GudTransport transport(opener, options);
  const Status s = transport.connect();
  if (!s.ok()) return true;  // a named failure is the expected outcome of bad replies
  const DisplaySpec& d = transport.display();
  try {
    validate(d);
  } catch (const Error&) {
    return false;  // the host accepted a display it cannot describe
  }
  if (static_cast<long>(d.width) * d.height > 65536) return true;
  LevelFrame frame(d.width, d.height, 1);
  for (size_t i = 0; i < frame.samples().size(); ++i) frame.samples()[i] = static_cast<uint8_t>(i % d.level_count());
  transport.push(frame, Rect{0, 0, d.width, d.height});
  frame.at(0, 0) = static_cast<uint8_t>((frame.at(0, 0) + 1) % d.level_count());
  transport.push(frame, Rect{0, 0, 1, 1});
  return true;
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"scene_json", scene_json_input},
      {"pfm", pfm_input},
      {"pnm", pnm_input},
      {"png", png_input},
      {"display_spec", display_spec_input},
      {"obj", obj_input},
      {"hid_descriptor", hid_descriptor_input},
      {"gud_replies", gud_replies_input},
  };
  return all;
}

}  // namespace phosphor::fuzz
