// The image readers take a path (they are the edge where files enter), so a fuzz input is
// written to a per-process file in /dev/shm (memory, no disk wear) and read back by path.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace phosphor::fuzz {

inline std::string write_input(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/phosphor-fuzz-" + std::to_string(getpid()) + "." + extension;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();  // the fuzzer cannot work without its scratch file
  if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  return path;
}

}  // namespace phosphor::fuzz
