add_library(phosphor_metrics error_metrics.cpp fourier.cpp vision_filter.cpp)
add_library(phosphor::metrics ALIAS phosphor_metrics)
target_link_libraries(phosphor_metrics PUBLIC phosphor::driver)
phosphor_target_defaults(phosphor_metrics)
# Transforms and filters over whole frames: worth optimising in RelWithDebInfo too.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(phosphor_metrics PRIVATE -O3)
endif()
