# libFuzzer targets, one per parser that takes outside input (fuzz/README.md).
# Built only with -DPHOSPHOR_BUILD_FUZZERS=ON and clang; scripts/fuzz.sh builds and runs them.
# The target bodies (targets.cpp) are also compiled into tests/fuzz with the normal build.
add_library(phosphor_fuzz_targets STATIC targets.cpp)
target_link_libraries(phosphor_fuzz_targets PUBLIC phosphor::shade phosphor::io phosphor::driver phosphor::hid_protocol)
target_include_directories(phosphor_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(phosphor_fuzz_targets)

set(PHOSPHOR_FUZZERS scene_json pfm pnm png display_spec obj hid_descriptor gud_replies)
foreach(t IN LISTS PHOSPHOR_FUZZERS)
  add_executable(${t}_fuzzer ${t}_fuzzer.cpp)
  target_link_libraries(${t}_fuzzer PRIVATE phosphor_fuzz_targets)
  phosphor_target_defaults(${t}_fuzzer)
  target_link_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer)
  list(APPEND PHOSPHOR_FUZZER_TARGETS ${t}_fuzzer)
endforeach()
add_custom_target(fuzzers DEPENDS ${PHOSPHOR_FUZZER_TARGETS})

# The seed corpora recorded from phosphor's own simulated devices and presets.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE phosphor::io phosphor::driver phosphor::sim phosphor::sim_hid
  nlohmann_json::nlohmann_json)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(fuzz_make_seeds)
