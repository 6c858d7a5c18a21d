add_library(phosphor_quantize
  blue_noise.cpp
  cells.cpp
  dbs.cpp
  error_diffusion.cpp
  level_map.cpp
  ordered.cpp
  ordered_packed.cpp
  quantizer.cpp
  random_dither.cpp
  variable_diffusion.cpp
)
add_library(phosphor::quantize ALIAS phosphor_quantize)
find_package(Threads REQUIRED)
target_link_libraries(phosphor_quantize PUBLIC phosphor::driver phosphor::metrics PRIVATE Threads::Threads)
phosphor_target_defaults(phosphor_quantize)
# The quantizer's inner loops are where the time goes: let the compiler unroll and
# vectorise them even in RelWithDebInfo (-O2) builds.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(phosphor_quantize PRIVATE -O3)
endif()
# DBS's c_pe updates are built for AVX-512, AVX2 and SSE2 (target_clones); GCC contracts
# a * b + c into an FMA by default in C++ even in ISO mode, and only the AVX clones have
# FMA, so the halftone would depend on the CPU. Off, every clone rounds the same.
set_source_files_properties(dbs.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
