# phosphor::testing — GoogleTest matchers for simulated framebuffers, a library other
# projects link: add_subdirectory(phosphor) then target_link_libraries(t phosphor::testing).
add_library(phosphor_testing framebuffer_compare.cpp framebuffer_matchers.cpp)
add_library(phosphor::testing ALIAS phosphor_testing)
target_link_libraries(phosphor_testing PUBLIC phosphor::driver phosphor::io GTest::gmock GTest::gtest)
phosphor_target_defaults(phosphor_testing)
