// libFuzzer entry point for the gud_replies target (fuzz/targets.h).
#include "fuzz/targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (!phosphor::fuzz::gud_replies_input(data, size)) __builtin_trap();
  return 0;
}
