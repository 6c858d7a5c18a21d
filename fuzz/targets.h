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
// Display spec JSON (io/display_spec_json.h); an accepted spec must validate and its
// encoding must invert exactly on a frame of its size.
bool display_spec_input(const uint8_t* data, size_t size);
// Wavefront OBJ through shade::load_obj_mesh (tinyobjloader + our checks).
bool obj_input(const uint8_t* data, size_t size);
// A HID report descriptor a device sends, then the Auxiliary Display layout found in it;
// every field of an accepted layout must lie inside its report.
bool hid_descriptor_input(const uint8_t* data, size_t size);
// Everything a GUD device answers (descriptor, formats, properties, connectors, modes,
// status bytes, stalls) as a stream of replies to the host's requests: probe, enable and a
// flush through GudTransport. See fuzz/README.md for the stream format.
bool gud_replies_input(const uint8_t* data, size_t size);

struct Target {
  const char* name;  // folder name under fuzz/corpus and fuzz/regressions
  bool (*run)(const uint8_t*, size_t);
};
const std::vector<Target>& targets();

}  // namespace phosphor::fuzz
