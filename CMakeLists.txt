cmake_minimum_required(VERSION 3.25)
project(phosphor VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PHOSPHOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHOSPHOR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PHOSPHOR_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(PHOSPHOR_WERROR "Treat warnings as errors" OFF)
option(PHOSPHOR_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang; see fuzz/README.md)" OFF)

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)

# Each room is a library; rooms only see each other through target links,
# which is how ARCHITECTURE.md's "who may import whom" is enforced.
add_subdirectory(driver)
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(host)
add_subdirectory(tools/phosphor)

if(PHOSPHOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(testing)
  add_subdirectory(tests)
endif()
if(PHOSPHOR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PHOSPHOR_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
