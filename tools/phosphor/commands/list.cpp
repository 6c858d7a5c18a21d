// list displays / list devices / list methods.
#include <cstdio>

#include "driver/presets.h"
#include "host/quantize/quantizer.h"
#include "tools/phosphor/command.h"
#include "tools/phosphor/push_target.h"

namespace phosphor::cli {
namespace {

PHOSPHOR_COMMAND(80, [](CLI::App& app, int& exit_code) {
  auto* list = app.add_subcommand("list", "list displays, methods or devices");
  list->require_subcommand(1);
  list->add_subcommand("displays", "display presets and their parameters")->callback([&exit_code] {
    for (const auto& d : display_presets()) {
      std::printf("%-18s %4dx%-4d %3d levels  %-11s %-12s %2d bpp  %s\n", d.name.c_str(), d.width,
                  d.height, d.level_count(), to_string(d.levels.spacing()).c_str(),
                  to_string(d.storage).c_str(), d.layout.bits_per_pixel, d.description.c_str());
      for (const std::string& line : describe_parameters(d)) std::printf("    %s\n", line.c_str());
    }
    exit_code = 0;
  });
  list->add_subcommand("devices", "displays `phosphor push --to` can reach: USB (GUD), HID bitmapped, simulated")
      ->callback([&exit_code] {
        for (const PushScheme& scheme : push_schemes()) {
          if (!scheme.list) continue;
          for (const std::string& line : scheme.list()) std::printf("%s\n", line.c_str());
        }
        exit_code = 0;
      });
  list->add_subcommand("methods", "quantizer methods")->callback([&exit_code] {
    for (const auto& m : quantize::methods()) {
      std::printf("%-24s %s\n", m.name.c_str(), m.description.c_str());
    }
    exit_code = 0;
  });
});

}  // namespace
}  // namespace phosphor::cli
