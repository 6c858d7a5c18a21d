# The stability suite (issue 7): its own main, so that `stability_test --table` can print
# the case/expectation/result table of docs/accuracy.md.
add_executable(stability_test stability_test.cpp shading_cases.cpp quantizer_cases.cpp storage_cases.cpp limit_cases.cpp)
target_link_libraries(stability_test PRIVATE phosphor::shade phosphor::quantize phosphor::metrics
  phosphor::io phosphor::driver GTest::gtest)
target_include_directories(stability_test PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(stability_test)
gtest_discover_tests(stability_test DISCOVERY_MODE PRE_TEST)
