// Push targets: the `--to SCHEME[:REST]` of `phosphor push`. Each backend registers its
// scheme in its own file with PHOSPHOR_PUSH_TARGET (usb and sim in commands/push.cpp; hid
// adds its own), so `push` and `list devices` never name a backend themselves.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "driver/display_spec.h"
#include "driver/transport.h"
#include "tools/phosphor/command.h"

namespace phosphor::cli {

// An opened target: the transport plus what keeps it working.
struct PushTarget {
  std::shared_ptr<void> keep_alive;  // objects the transport points into; destroyed last
  std::unique_ptr<Transport> transport;
  // Reaches the device and learns its display; called once before the first frame.
  std::function<Status()> connect;
  // After the last frame: e.g. the simulated display writes screen.png into `out_dir`.
  // Returns the files written.
  std::function<std::vector<std::string>(const std::string& out_dir)> finish;
};

struct PushTargetRequest {
  std::string rest;                    // after "scheme:" ("" when just "scheme")
  std::optional<DisplaySpec> display;  // --display, when given
};

struct PushScheme {
  std::string scheme;  // "usb"
  std::string usage;   // "usb[:VID:PID]  a GUD display over libusb (default VID:PIDs …)"
  // Throws Error(kInvalidInput) for a malformed `rest`.
  std::function<PushTarget(const PushTargetRequest&)> open;
  // Lines for `phosphor list devices` (each a device and the --to that reaches it).
  std::function<std::vector<std::string>()> list;
};

struct PushSchemeRegistrar {
  explicit PushSchemeRegistrar(PushScheme scheme);
};

const std::vector<PushScheme>& push_schemes();
// Splits "usb:1d50:614d" at the first ':' and finds the scheme; throws Error(kInvalidInput)
// naming the known schemes.
PushTarget open_push_target(const std::string& to, const std::optional<DisplaySpec>& display);

}  // namespace phosphor::cli

#define PHOSPHOR_PUSH_TARGET(scheme_value) \
  static const ::phosphor::cli::PushSchemeRegistrar PHOSPHOR_CONCAT(phosphor_push_scheme_, __LINE__)(scheme_value)
