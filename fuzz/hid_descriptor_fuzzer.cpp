// libFuzzer entry point for the hid_descriptor target (fuzz/targets.h).
#include "fuzz/targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!phosphor::fuzz::hid_descriptor_input(data, size)) __builtin_trap();
  return 0;
}
