// phosphor: the command line. Subcommands live in commands/ and register themselves;
// any phosphor::Error becomes one stderr line and a non-zero exit.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "driver/error.h"
#include "tools/phosphor/command.h"

int main(int argc, char** argv) {
  CLI::App app{
      "phosphor: display-device simulator and framebuffer driver for limited-intensity raster displays"};
  app.require_subcommand(1);
  int exit_code = 0;
  phosphor::cli::setup_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const phosphor::Error& e) {
    std::fprintf(stderr, "phosphor: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phosphor: internal error: %s\n", e.what());
    return 70;
  }
  return exit_code;
}
