phosphor_test(fuzz_regression_test
  SOURCES fuzz_regression_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/targets.cpp
  LIBS phosphor::shade phosphor::io phosphor::driver phosphor::hid_protocol)
target_compile_definitions(fuzz_regression_test PRIVATE PHOSPHOR_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
