// libFuzzer entry point for the display_spec target (fuzz/targets.h).
#include "fuzz/targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!phosphor::fuzz::display_spec_input(data, size)) __builtin_trap();
  return 0;
}
