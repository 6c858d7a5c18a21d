# libFuzzer targets, one per parser that takes outside input (fuzz/README.md).
# Built only with -DPHOSPHOR_BUILD_FUZZERS=ON and clang; scripts/fuzz.sh builds and runs them.
# The target bodies (targets.cpp) are also compiled into tests/fuzz with the normal build.
add_library(phosphor_fuzz_targets STATIC targets.cpp)
target_link_libraries(phosphor_fuzz_targets PUBLIC phosphor::shade phosphor::io)
target_include_directories(phosphor_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(phosphor_fuzz_targets)

set(PHOSPHOR_FUZZERS scene_json pfm pnm png)
foreach(t IN LISTS PHOSPHOR_FUZZERS)
  add_executable(${t}_fuzzer ${t}_fuzzer.cpp)
  target_link_libraries(${t}_fuzzer PRIVATE phosphor_fuzz_targets)
  phosphor_target_defaults(${t}_fuzzer)
  target_link_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer)
  list(APPEND PHOSPHOR_FUZZER_TARGETS ${t}_fuzzer)
endforeach()
add_custom_target(fuzzers DEPENDS ${PHOSPHOR_FUZZER_TARGETS})
