// phosphor serve-usbip --display D [--port 3240]: exports the simulated GUD display over
// USB/IP, so a Linux host (vhci-hcd) attaches it with `usbip attach` and its own gud driver
// drives it like hardware. With --out, what the display shows is written there.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "driver/usb/libusb_link.h"
#include "io/display_spec_json.h"
#include "io/image_io.h"
#include "sim/bridge/usbip_server.h"
#include "sim/gud/gud_display.h"
#include "sim/screen.h"
#include "tools/phosphor/command.h"

namespace phosphor::cli {
namespace {

sim::bridge::UsbipServer* g_server = nullptr;
extern "C" void stop_on_signal(int) {
  if (g_server) g_server->stop();  // writes one byte to a pipe: async-signal-safe
}

struct ServeFlags {
  std::string display;
  int port = 3240;
  std::string bind = "127.0.0.1";
  std::string busid = "1-1";
  std::string id = "1d50:614d";
  bool lz4 = false;
  bool once = false;
  std::string out;
};

void save(sim::gud_sim::GudDisplay& display, const std::string& out) {
  std::filesystem::create_directories(out);
  sim::ScreenOptions screen;
  screen.theme = display.config().spec.theme;
  write_png((std::filesystem::path(out) / "screen.png").string(),
            sim::render_screen(display.model().relative_light(), screen));
  const bool colour = display.config().spec.is_colour();  // k of r, g, b: a PPM
  write_pnm((std::filesystem::path(out) / (colour ? "levels.ppm" : "levels.pgm")).string(), display.levels(),
            display.config().spec.level_count() - 1);
}

int run_serve(const ServeFlags& f) {
  const auto id = usb::parse_usb_id(f.id);
  if (!id) throw Error(ErrorCode::kInvalidInput, "--id " + f.id + ": expected VID:PID, e.g. 1d50:614d");
  sim::gud_sim::GudDisplayConfig c;
  c.spec = resolve_display(f.display);
  c.lz4 = f.lz4;
  c.vendor_id = id->vendor;
  c.product_id = id->product;
  auto device = std::make_shared<sim::gud_sim::GudUsbDevice>(c);
  sim::bridge::UsbipServer server(device, {f.bind, f.port, f.busid});
  if (Status s = server.listen(); !s.ok()) throw Error(s.code, "serve-usbip: " + s.to_string());
  uint64_t saved_strips = 0;
  if (!f.out.empty()) {
    server.on_transfer([&] {
      auto& d = device->display();
      if (d.stats().strips_completed != saved_strips) {
        saved_strips = d.stats().strips_completed;
        save(d, f.out);
      }
    });
  }
  g_server = &server;
  std::signal(SIGINT, stop_on_signal);
  std::signal(SIGTERM, stop_on_signal);
  std::printf("serve-usbip: GUD display '%s' (%dx%d, %d levels) as %s, busid %s, listening on %s:%d\n",
              c.spec.name.c_str(), c.spec.width, c.spec.height, c.spec.level_count(), f.id.c_str(), f.busid.c_str(),
              f.bind.c_str(), server.port());
  std::printf("attach from a Linux host: sudo modprobe vhci-hcd && sudo usbip attach -r <this host> -b %s\n",
              f.busid.c_str());
  std::fflush(stdout);
  const Status s = server.serve(f.once);
  g_server = nullptr;
  const auto st = server.stats();
  std::printf("serve-usbip: %llu connection(s), %llu import(s), %llu URBs, %llu bytes received, %llu strips shown\n",
              static_cast<unsigned long long>(st.connections), static_cast<unsigned long long>(st.imports),
              static_cast<unsigned long long>(st.submits), static_cast<unsigned long long>(st.bytes_out),
              static_cast<unsigned long long>(device->display().stats().strips_completed));
  if (!s.ok()) throw Error(s.code, "serve-usbip: " + s.to_string());
  return 0;
}

PHOSPHOR_COMMAND(70, [](CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ServeFlags>();
  auto* cmd = app.add_subcommand("serve-usbip", "export the simulated GUD display over USB/IP (usbip attach)");
  cmd->add_option("--display,-d", f->display, "display preset or spec .json")->required();
  cmd->add_option("--port", f->port, "TCP port (0: any free port)")->check(CLI::Range(0, 65535))->capture_default_str();
  cmd->add_option("--bind", f->bind, "IPv4 address to listen on (0.0.0.0: every interface)")->capture_default_str();
  cmd->add_option("--busid", f->busid, "USB/IP bus id the host imports")->capture_default_str();
  cmd->add_option("--id", f->id, "VID:PID the device reports")->capture_default_str();
  cmd->add_flag("--lz4", f->lz4, "offer LZ4 compression");
  cmd->add_flag("--once", f->once, "exit when the first attached host detaches");
  cmd->add_option("--out,-o", f->out, "write screen.png and levels.pgm here whenever a strip lands");
  cmd->callback([f, &exit_code] { exit_code = run_serve(*f); });
});

}  // namespace
}  // namespace phosphor::cli
