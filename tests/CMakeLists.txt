include(GoogleTest)

# phosphor_test(NAME SOURCES... LIBS ...): one GoogleTest binary, its cases discovered
# by ctest at test time (so sanitizer builds do not run binaries while building).
function(phosphor_test name)
  cmake_parse_arguments(T "" "LAUNCHER" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_LAUNCHER)
    # Discovery and every test case run through the launcher (gtest_discover_tests reads it).
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR ${T_LAUNCHER})
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  phosphor_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "PHOSPHOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# phosphor_umockdev_test(NAME SOURCES... LIBS ...): a test that drives the real libusb (or
# hidapi-libusb) against simulated devices through sim/bridge's umockdev bridge; ctest runs
# it under umockdev's preload (sanitizer-aware launcher). Never skipped: umockdev is required.
function(phosphor_umockdev_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  phosphor_test(${name} SOURCES ${T_SOURCES} LIBS ${T_LIBS} phosphor::sim_umockdev
    PkgConfig::LIBUSB LAUNCHER ${PHOSPHOR_UMOCKDEV_RUN})
endfunction()

add_subdirectory(driver)
add_subdirectory(io)
add_subdirectory(host)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(testing)
add_subdirectory(fuzz)
add_subdirectory(stability)
