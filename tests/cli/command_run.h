// Runs a shell command (the phosphor binary, as a user would) and captures what it prints.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace phosphor::testing {

struct CommandRun {
  int code;         // exit status; -1 when the command did not exit normally
  std::string out;  // stdout and stderr together
};

inline CommandRun run_command(const std::string& command) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace phosphor::testing
