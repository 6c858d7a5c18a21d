// The body of every fuzz target, one function per parser that takes outside input. The
// libFuzzer mains (*_fuzzer.cpp, clang only) call them, and tests/fuzz replays the seed
// corpora and every past finding (fuzz/regressions/) through the same functions with the
// normal build, so a crash found once stays a test.
//
// Contract of each function: it returns true when the parser either accepted the input
// and produced sane output or refused it with phosphor::Error; false when the output broke
// an invariant (NaN, a negative intensity, a wrong channel count). Anything else escaping
// (another exception type, a crash, a sanitizer report) is a finding too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace phosphor::fuzz {

bool scene_json_input(const uint8_t* data, size_t size);
bool pfm_input(const uint8_t* data, size_t size);
bool pnm_input(const uint8_t* data, size_t size);
bool png_input(const uint8_t* data, size_t size);

struct Target {
  const char* name;  // folder name under fuzz/corpus and fuzz/regressions
  bool (*run)(const uint8_t*, size_t);
};
const std::vector<Target>& targets();

}  // namespace phosphor::fuzz
