# Warnings for every phosphor target; applied through phosphor_target_defaults().
add_library(phosphor_warnings INTERFACE)
target_compile_options(phosphor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local)
if(PHOSPHOR_WERROR)
  target_compile_options(phosphor_warnings INTERFACE -Werror)
endif()

add_library(phosphor_sanitize INTERFACE)
if(PHOSPHOR_SANITIZE)
  target_compile_options(phosphor_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(phosphor_sanitize INTERFACE -fsanitize=address,undefined)
endif()

function(phosphor_target_defaults target)
  target_link_libraries(${target} PRIVATE phosphor_warnings)
  target_link_libraries(${target} PUBLIC phosphor_sanitize)
endfunction()
