# Warnings for every phosphor target; applied through phosphor_target_defaults().
add_library(phosphor_warnings INTERFACE)
target_compile_options(phosphor_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(phosphor_warnings INTERFACE -Wshadow=local)  # GCC's spelling only
endif()
if(PHOSPHOR_WERROR)
  target_compile_options(phosphor_warnings INTERFACE -Werror)
endif()

add_library(phosphor_sanitize INTERFACE)
if(PHOSPHOR_SANITIZE)
  target_compile_options(phosphor_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(phosphor_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# Fuzzers: every phosphor library is instrumented for libFuzzer's coverage feedback and
# checked by ASan + UBSan; only the fuzz targets themselves link the libFuzzer main.
if(PHOSPHOR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PHOSPHOR_BUILD_FUZZERS needs clang: configure with "
                        "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 (scripts/fuzz.sh does)")
  endif()
  target_compile_options(phosphor_sanitize INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(phosphor_sanitize INTERFACE -fsanitize=address,undefined)
endif()

function(phosphor_target_defaults target)
  target_link_libraries(${target} PRIVATE phosphor_warnings)
  target_link_libraries(${target} PUBLIC phosphor_sanitize)
endfunction()
