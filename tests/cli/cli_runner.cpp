#include "tests/cli/cli_runner.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace phosphor::testing {

namespace {
CommandResult run_shell(const std::string& shell_command) {
  CommandResult r;
  FILE* p = popen(shell_command.c_str(), "r");
  if (!p) {
    r.output = "popen failed: " + shell_command;
    return r;
  }
  std::array<char, 4096> buf;
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
}  // namespace

CommandResult run_command(const std::string& command) { return run_shell(command + " 2>&1"); }

CommandResult run_command(const std::string& command, const std::string& stderr_file) {
  CommandResult r = run_shell(command + " 2>" + stderr_file);
  std::stringstream err;
  err << std::ifstream(stderr_file).rdbuf();
  r.error = err.str();
  return r;
}

}  // namespace phosphor::testing
