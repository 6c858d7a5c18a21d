// phosphor push (SCENE.json | IMAGE)... --to usb[:VID:PID] | hid[:PATH] | sim:PRESET
// Renders or loads each input, quantizes it for the target's display, and sends the frames
// through a FramePump (one in flight, later ones coalesced) at --fps, with a progress line.
// The usb and sim targets live here; other backends register their scheme in their own file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>
#include <unistd.h>

#include "driver/encode.h"
#include "driver/frame_pump.h"
#include "driver/presets.h"
#include "driver/protocol/gud.h"
#include "driver/usb/gud_transport.h"
#include "driver/usb/libusb_link.h"
#include "host/quantize/quantizer.h"
#include "host/shade/renderer.h"
#include "host/shade/scene_json.h"
#include "io/display_spec_json.h"
#include "io/image_io.h"
#include "sim/bridge/in_process_link.h"
#include "sim/gud/gud_display.h"
#include "sim/screen.h"
#include "tools/phosphor/command.h"
#include "tools/phosphor/push_target.h"

namespace phosphor::cli {
namespace {

std::string hex4(uint16_t v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04x", v);
  return b;
}

// ---- usb[:VID:PID] ----------------------------------------------------------------------

std::vector<gud::UsbId> default_ids() { return {std::begin(gud::kDefaultIds), std::end(gud::kDefaultIds)}; }

PushTarget open_usb(const PushTargetRequest& r) {
  std::vector<gud::UsbId> ids = default_ids();
  if (!r.rest.empty()) {
    auto id = usb::parse_usb_id(r.rest);
    if (!id) {
      throw Error(ErrorCode::kInvalidInput, "--to usb:" + r.rest + ": expected usb:VID:PID with four hex digits each, "
                                            "e.g. usb:1d50:614d (see 'phosphor list devices')");
    }
    ids = {*id};
  }
  usb::GudTransportOptions o;
  o.display = r.display;
  auto t = std::make_unique<usb::GudTransport>(usb::libusb_opener(ids), o);
  usb::GudTransport* raw = t.get();
  PushTarget target;
  target.transport = std::move(t);
  target.connect = [raw] { return raw->connect(); };
  target.finish = [](const std::string&) { return std::vector<std::string>{}; };
  return target;
}

std::vector<std::string> list_usb() {
  std::vector<std::string> lines;
  std::vector<usb::UsbDeviceListing> devices;
  if (Status s = usb::list_usb_devices(devices); !s.ok()) {
    return {"usb   (no USB devices can be listed here: " + s.to_string() + ")"};
  }
  for (const auto& d : devices) {
    const std::string id = hex4(d.identity.vendor_id) + ":" + hex4(d.identity.product_id);
    char where[32];
    std::snprintf(where, sizeof where, "%03d:%03d", d.identity.bus, d.identity.address);
    std::string line = "usb   " + std::string(where) + " " + id;
    if (!d.identity.product.empty()) line += "  \"" + d.identity.manufacturer + " " + d.identity.product + "\"";
    if (!d.has_vendor_interface) {
      lines.push_back(line + "  (no vendor-class interface: not a GUD display)");
      continue;
    }
    if (!d.open_error.empty()) {
      lines.push_back(line + "  cannot open: " + d.open_error);
      continue;
    }
    // Probe without enabling: the descriptor, formats and mode, read as the driver would.
    usb::GudTransportOptions o;
    o.timeouts = {1000, 1000};
    std::vector<std::unique_ptr<usb::UsbLink>> links;
    usb::libusb_opener({{d.identity.vendor_id, d.identity.product_id}})(links);
    std::string gud_text = "vendor-class interface, no GUD descriptor";
    for (auto& link : links) {
      if (link->identity().bus != d.identity.bus || link->identity().address != d.identity.address) continue;
      usb::GudHost host(*link, o.timeouts);
      usb::GudDeviceInfo info;
      const Status s = host.probe(info);
      if (!s.ok()) {
        gud_text = "not usable as a GUD display: " + s.to_string();
        break;
      }
      std::string formats;
      for (uint8_t f : info.formats) formats += (formats.empty() ? "" : ",") + std::string(gud::format_name(f));
      const auto& m = info.mode();
      gud_text = "GUD display " + std::to_string(m.hdisplay) + "x" + std::to_string(m.vdisplay) + " " + formats +
                 (info.lz4 ? " LZ4" : "") + ", buffer " + std::to_string(info.buffer_size) + " B  --to usb:" + id;
    }
    lines.push_back(line + "  " + gud_text);
  }
  if (devices.empty()) lines.push_back("usb   (no USB devices)");
  return lines;
}

PHOSPHOR_PUSH_TARGET((PushScheme{
    "usb", "usb[:VID:PID]   a GUD display over libusb (default VID:PIDs 1d50:614d, 16d0:10a9)", open_usb, list_usb}));

// ---- sim:PRESET ---------------------------------------------------------------------------

// The simulated GUD display, driven through the same GUD host code over the in-process bridge.
struct SimRig {
  std::shared_ptr<sim::gud_sim::GudUsbDevice> device;
  std::unique_ptr<sim::bridge::InProcessBus> bus;
};

PushTarget open_sim(const PushTargetRequest& r) {
  if (r.rest.empty() && !r.display) {
    throw Error(ErrorCode::kInvalidInput,
                "--to sim needs a display: sim:PRESET (e.g. sim:ssd1306-128x64; see 'phosphor list displays')");
  }
  const DisplaySpec spec = r.rest.empty() ? *r.display : resolve_display(r.rest);
  if (r.display && !r.rest.empty() && r.display->name != spec.name) {
    throw Error(ErrorCode::kInvalidInput, "--to sim:" + r.rest + " and --display " + r.display->name +
                                              " disagree; give one of them");
  }
  auto rig = std::make_shared<SimRig>();
  sim::gud_sim::GudDisplayConfig c;
  c.spec = spec;
  rig->device = std::make_shared<sim::gud_sim::GudUsbDevice>(c);
  rig->bus = std::make_unique<sim::bridge::InProcessBus>(rig->device);
  usb::GudTransportOptions o;
  o.display = spec;
  o.scheme = "sim";
  o.name = "sim:" + spec.name;
  auto t = std::make_unique<usb::GudTransport>(rig->bus->opener(), o);
  usb::GudTransport* raw = t.get();
  PushTarget target;
  target.transport = std::move(t);
  target.connect = [raw] { return raw->connect(); };
  target.finish = [rig, spec](const std::string& out_dir) {
    std::filesystem::create_directories(out_dir);
    sim::DisplayModel model = rig->device->display().model();
    sim::ScreenOptions screen;
    screen.theme = spec.theme;
    const std::string png = (std::filesystem::path(out_dir) / "screen.png").string();
    write_png(png, sim::render_screen(model.relative_light(), screen));
    const std::string pgm =
        (std::filesystem::path(out_dir) / (spec.is_colour() ? "levels.ppm" : "levels.pgm")).string();
    write_pnm(pgm, rig->device->display().levels(), spec.level_count() - 1);
    return std::vector<std::string>{png, pgm};
  };
  target.keep_alive = rig;
  return target;
}

std::vector<std::string> list_sim() {
  std::vector<std::string> lines;
  for (const auto& d : display_presets()) {
    lines.push_back("sim   " + d.name + "  simulated GUD display " + std::to_string(d.width) + "x" +
                    std::to_string(d.height) + ", " + std::to_string(d.level_count()) + " levels, in process  --to sim:" +
                    d.name);
  }
  return lines;
}

PHOSPHOR_PUSH_TARGET((PushScheme{"sim", "sim:PRESET      the simulated GUD display in process (any display preset or spec .json)",
                                 open_sim, list_sim}));

// ---- the command ---------------------------------------------------------------------------

bool is_scene(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".json" || ext == ".JSON";
}

// An input as read before any device is opened, so that a missing or bad file is the
// error a user sees rather than whatever the device search says: a scene parsed, or an
// image decoded once to check it (it is decoded again for the display once that is known,
// grey or colour).
struct PushInput {
  std::string path;
  std::optional<shade::Scene> scene;
};

std::vector<PushInput> read_inputs(const std::vector<std::string>& paths, bool linear_image) {
  std::vector<PushInput> inputs;
  for (const std::string& path : paths) {
    PushInput in{path, std::nullopt};
    if (is_scene(path)) in.scene = shade::load_scene(path);
    else load_linear_image(path, linear_image, false);
    inputs.push_back(std::move(in));
  }
  return inputs;
}

LevelFrame make_levels(const PushInput& input, bool linear_image, const DisplaySpec& d,
                       const quantize::Method& method, const quantize::Options& q) {
  const int n = method.expand;
  const int w = (d.width + n - 1) / n, h = (d.height + n - 1) / n;
  Frame<float> linear;
  if (input.scene) {
    shade::RenderOptions render;
    render.colour = d.is_colour();
    linear = shade::render(*input.scene, w, h, render, nullptr);
  } else {
    linear = fit_to_display(load_for_display(input.path, linear_image, d), w, h);
  }
  LevelFrame levels = quantize_for_display(method, linear, d, q);
  if (n > 1) levels = quantize::crop(levels, d.width, d.height);
  return levels;
}

struct PushFlags {
  std::vector<std::string> inputs;
  std::string to;
  std::string display;
  std::string method = "ordered2";
  std::string out;
  uint64_t seed = 1;
  int threads = 1;
  double fps = 30.0;
  int repeat = 1;
  bool linear = false;
};

int run_push(const PushFlags& f) {
  std::optional<DisplaySpec> display;
  if (!f.display.empty()) display = resolve_display(f.display);
  const quantize::Method& method = quantize::find_method(f.method);
  const std::vector<PushInput> inputs = read_inputs(f.inputs, f.linear);
  PushTarget target = open_push_target(f.to, display);
  if (Status s = target.connect(); !s.ok()) {
    throw Error(s.code, "--to " + f.to + ": " + s.to_string());
  }
  Transport& transport = *target.transport;
  const DisplaySpec& d = transport.display();
  std::fprintf(stderr, "push: %s, %dx%d, %d levels\n", transport.name().c_str(), d.width, d.height, d.level_count());

  quantize::Options q;
  q.seed = f.seed;
  q.threads = f.threads;
  std::vector<LevelFrame> frames;
  for (const PushInput& input : inputs) frames.push_back(make_levels(input, f.linear, d, method, q));

  const bool tty = ::isatty(2) != 0;
  const size_t total = frames.size() * static_cast<size_t>(f.repeat);
  const auto period = std::chrono::duration<double>(f.fps > 0 ? 1.0 / f.fps : 0.0);
  const auto start = std::chrono::steady_clock::now();
  std::vector<PumpOutcome> outcomes;
  {
    FramePump pump(transport);
    auto progress = [&](size_t submitted, bool last) {
      const PumpStats st = pump.stats();
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "%sframe %zu/%zu  delivered %llu  unchanged %llu  coalesced %llu  failed %llu  %.1f fps%s",
                   tty ? "\r" : "", submitted, total, static_cast<unsigned long long>(st.delivered),
                   static_cast<unsigned long long>(st.unchanged), static_cast<unsigned long long>(st.coalesced),
                   static_cast<unsigned long long>(st.failed), secs > 0 ? static_cast<double>(submitted) / secs : 0.0,
                   (tty && !last) ? "" : "\n");
    };
    size_t submitted = 0;
    for (int r = 0; r < f.repeat; ++r) {
      for (const LevelFrame& frame : frames) {
        std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                  period * static_cast<double>(submitted)));
        pump.submit(frame);
        ++submitted;
        if (submitted < total && (tty || submitted % 10 == 0)) progress(submitted, false);
      }
    }
    pump.drain();
    progress(submitted, true);
    outcomes = pump.take_outcomes();
  }
  int failures = 0;
  std::string last_error;
  for (const PumpOutcome& o : outcomes) {
    if (o.status.ok() || o.coalesced_into) continue;
    ++failures;
    const std::string e = o.status.to_string();
    if (e != last_error) std::fprintf(stderr, "frame %llu: %s\n", static_cast<unsigned long long>(o.sequence), e.c_str());
    last_error = e;
  }
  if (!f.out.empty()) {
    for (const std::string& file : target.finish(f.out)) std::printf("%s\n", file.c_str());
  }
  if (failures) {
    std::fprintf(stderr, "push: %d of %zu frames failed\n", failures, total);
    return 1;
  }
  return 0;
}

PHOSPHOR_COMMAND(60, [](CLI::App& app, int& exit_code) {
  auto f = std::make_shared<PushFlags>();
  std::string targets;
  for (const PushScheme& s : push_schemes()) targets += "\n  " + s.usage;
  auto* cmd = app.add_subcommand("push", "send frames to a display device (USB GUD, HID bitmapped, simulated)");
  cmd->add_option("inputs", f->inputs, "scene .json files or images (PNG/PGM/PFM); several make a sequence")
      ->required();
  cmd->add_option("--to", f->to, "target:" + targets)->required();
  cmd->add_option("--display,-d", f->display,
                  "the display behind the device (preset or spec .json); default: what the device reports");
  cmd->add_option("--method,-m", f->method, "quantizer method (see 'phosphor list methods')")->capture_default_str();
  cmd->add_option("--fps", f->fps, "frames per second for sequences (0: as fast as the device takes them)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--repeat", f->repeat, "send the sequence this many times")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--out,-o", f->out, "write what a simulated target shows (screen.png, levels.pgm) here");
  cmd->add_option("--seed", f->seed, "seed for methods with random choices")->capture_default_str();
  cmd->add_option("--threads", f->threads, "quantizer threads")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_flag("--linear", f->linear, "PNG/PGM codes are linear intensity, not sRGB");
  cmd->callback([f, &exit_code] { exit_code = run_push(*f); });
});

}  // namespace
}  // namespace phosphor::cli
