// Writes the seed corpora that come from phosphor's own devices and presets, so the
// fuzzers start from real conversations: every preset as a display spec file, the HID
// report descriptors the simulated HID display declares, and GUD reply streams recorded
// from the simulated GUD display answering the real host (fuzz/README.md).
//   make_seeds OUT_DIR   (writes OUT_DIR/display_spec, OUT_DIR/hid_descriptor, OUT_DIR/gud_replies)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "driver/presets.h"
#include "driver/usb/gud_transport.h"
#include "io/display_spec_json.h"
#include "sim/bridge/in_process_link.h"
#include "sim/gud/gud_display.h"
#include "sim/hid/hid_display_device.h"

namespace fs = std::filesystem;
using namespace phosphor;

namespace {

void write(const fs::path& p, const std::vector<uint8_t>& bytes) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                           static_cast<std::streamsize>(bytes.size()));
}

// Wraps the in-process link and records every answer in the stream format of
// fuzz/targets.cpp's FuzzLink: control IN [status, length LE16, bytes], OUT [status].
class RecordingLink : public usb::UsbLink {
 public:
  RecordingLink(std::unique_ptr<usb::UsbLink> inner, std::vector<uint8_t>& out) : inner_(std::move(inner)), out_(out) {}
  std::string describe() const override { return inner_->describe(); }
  const usb::DeviceIdentity& identity() const override { return inner_->identity(); }
  std::vector<usb::InterfaceInfo> interfaces() const override { return inner_->interfaces(); }
  Status claim(uint8_t i) override { return inner_->claim(i); }
  Status control_in(uint8_t a, uint8_t b, uint16_t c, uint16_t d, std::span<uint8_t> buffer, size_t& received,
                    int t) override {
    const Status s = inner_->control_in(a, b, c, d, buffer, received, t);
    out_.push_back(code(s));
    if (s.ok()) {
      out_.push_back(static_cast<uint8_t>(received & 0xff));
      out_.push_back(static_cast<uint8_t>(received >> 8));
      out_.insert(out_.end(), buffer.begin(), buffer.begin() + received);
    }
    return s;
  }
  Status control_out(uint8_t a, uint8_t b, uint16_t c, uint16_t d, std::span<const uint8_t> data, int t) override {
    const Status s = inner_->control_out(a, b, c, d, data, t);
    out_.push_back(code(s));
    return s;
  }
  Status bulk_out(uint8_t e, std::span<const uint8_t> data, size_t& sent, int t) override {
    const Status s = inner_->bulk_out(e, data, sent, t);
    out_.push_back(code(s));
    return s;
  }

 private:
  static uint8_t code(const Status& s) { return s.ok() ? 0 : (s.code == ErrorCode::kPipe ? 0xf0 : 0xf1); }
  std::unique_ptr<usb::UsbLink> inner_;
  std::vector<uint8_t>& out_;
};

std::vector<uint8_t> record_gud(const sim::gud_sim::GudDisplayConfig& config) {
  auto device = std::make_shared<sim::gud_sim::GudUsbDevice>(config);
  sim::bridge::InProcessBus bus(device);
  std::vector<uint8_t> stream;
  usb::LinkOpener opener = [&](std::vector<std::unique_ptr<usb::UsbLink>>& c) -> Status {
    std::vector<std::unique_ptr<usb::UsbLink>> inner;
    const Status s = bus.opener()(inner);
    for (auto& l : inner) c.push_back(std::make_unique<RecordingLink>(std::move(l), stream));
    return s;
  };
  usb::GudTransportOptions o;
  o.scheme = "sim";
  usb::GudTransport transport(opener, o);
  if (!transport.connect().ok()) std::fprintf(stderr, "make_seeds: GUD connect failed\n");
  const DisplaySpec& d = transport.display();
  LevelFrame frame(d.width, d.height, 1);
  transport.push(frame, Rect{0, 0, d.width, d.height});
  frame.at(0, 0) = 1;
  transport.push(frame, Rect{0, 0, 1, 1});
  return stream;
}

DisplaySpec small(const std::string& preset, int w, int h) {
  DisplaySpec s = find_display_preset(preset);
  s.width = w;
  s.height = h;
  s.layout.pitch_bytes = 0;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds OUT_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* d : {"display_spec", "hid_descriptor", "gud_replies"}) fs::create_directories(out / d);
  for (const DisplaySpec& p : display_presets()) {
    std::ofstream(out / "display_spec" / (p.name + ".json")) << display_spec_to_json(p).dump(1) << "\n";
  }
  int n = 0;
  for (const DisplaySpec& spec : {small("bilevel-640x480", 16, 8), small("epd4-800x480", 8, 4),
                                  small("crt32-640x480", 8, 4)}) {
    sim::HidDisplayConfig hc;
    hc.spec = spec;
    hc.spec.layout.bits_per_pixel = spec.level_count() == 2 ? 1 : spec.level_count() <= 4 ? 2 : 8;
    hc.brightness = n % 2 == 0;
    write(out / "hid_descriptor" / ("sim-display-" + std::to_string(n) + ".bin"),
          sim::hid_display_report_descriptor(hc));
    sim::gud_sim::GudDisplayConfig gc;
    gc.spec = spec;
    gc.lz4 = n == 1;
    gc.flags = n == 2 ? gud::kDisplayFlagStatusOnSet : 0;
    write(out / "gud_replies" / ("sim-display-" + std::to_string(n) + ".bin"), record_gud(gc));
    ++n;
  }
  std::printf("make_seeds: wrote seeds under %s\n", out.c_str());
  return 0;
}
