include(GoogleTest)

# phosphor_test(NAME SOURCES... LIBS ...): one GoogleTest binary, its cases discovered
# by ctest at test time (so sanitizer builds do not run binaries while building).
function(phosphor_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  phosphor_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "PHOSPHOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(driver)
add_subdirectory(io)
add_subdirectory(host)
add_subdirectory(sim)
add_subdirectory(cli)
