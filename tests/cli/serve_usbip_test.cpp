// `phosphor serve-usbip` as a user runs it: a USB/IP client (what vhci-hcd is, written from
// the protocol) attaches over loopback, the GUD host pushes a frame, and the server's
// levels.pgm holds it bit for bit.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <cstring>
#include <unistd.h>

#include "driver/presets.h"
#include "driver/usb/gud_transport.h"
#include "io/image_io.h"
#include "tests/testing/gud_fixtures.h"
#include "tests/testing/usbip_client.h"

namespace phosphor {
namespace {

TEST(ServeUsbip, HostAttachesPushesAFrameAndTheServerShowsIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("phosphor-usbip-" + std::to_string(::getpid()));
  const std::string cmd = std::string(PHOSPHOR_BIN) + " serve-usbip --display ssd1306-128x64 --port 0 --once --out " +
                          dir.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char line[512];
  int port = 0;
  std::string text;
  while (port == 0 && fgets(line, sizeof line, p)) {
    text += line;
    if (const char* at = strstr(line, "listening on 127.0.0.1:")) port = std::atoi(at + 23);
  }
  ASSERT_GT(port, 0) << text;
  const DisplaySpec spec = find_display_preset("ssd1306-128x64");
  const LevelFrame frame = testing::test_pattern(spec.width, spec.height, 2, 21);
  {
    usb::GudTransportOptions o;
    o.display = spec;
    o.timeouts = {1000, 1000};
    usb::GudTransport t(
        [port](std::vector<std::unique_ptr<usb::UsbLink>>& out) {
          std::unique_ptr<testing::UsbipLink> link;
          Status s = testing::UsbipLink::attach(port, "1-1", link);
          if (s.ok()) out.push_back(std::move(link));
          return s;
        },
        o);
    const Status s = t.push(frame, {0, 0, spec.width, spec.height});
    ASSERT_TRUE(s.ok()) << s.to_string();
  }  // detach: the --once server exits
  while (fgets(line, sizeof line, p)) text += line;
  EXPECT_EQ(pclose(p), 0) << text;
  EXPECT_NE(text.find("1 import(s)"), std::string::npos) << text;
  const Frame<uint16_t> shown = read_pnm((dir / "levels.pgm").string()).samples;
  ASSERT_EQ(shown.width(), spec.width);
  size_t differing = 0;
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) differing += shown.at(x, y) != frame.at(x, y);
  EXPECT_EQ(differing, 0u);
  EXPECT_TRUE(fs::exists(dir / "screen.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace phosphor
