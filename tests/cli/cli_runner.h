// Runs the phosphor command (or any shell command) the way a user does, for the CLI tests:
// the exit status and what the process printed. One helper for every tests/cli test.
#pragma once

#include <string>

namespace phosphor::testing {

struct CommandResult {
  int exit_code = -1;  // the process's exit status; -1 if it did not exit normally
  std::string output;  // stdout, with stderr merged in unless it was sent to a file
  std::string error;   // stderr, when it was sent to a file
};

// `command` through the shell, stdout and stderr merged into `output`.
CommandResult run_command(const std::string& command);
// `command` through the shell, stderr into `stderr_file` and read back into `error`, so a
// test can tell what went where (e.g. a progress bar on stderr, a table on stdout).
CommandResult run_command(const std::string& command, const std::string& stderr_file);

// The phosphor binary under test with `args` (tests compile with PHOSPHOR_BIN set to it).
#ifdef PHOSPHOR_BIN
inline CommandResult run_phosphor(const std::string& args) {
  return run_command(std::string(PHOSPHOR_BIN) + " " + args);
}
inline CommandResult run_phosphor(const std::string& args, const std::string& stderr_file) {
  return run_command(std::string(PHOSPHOR_BIN) + " " + args, stderr_file);
}
#endif

}  // namespace phosphor::testing
