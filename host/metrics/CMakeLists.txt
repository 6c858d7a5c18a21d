add_library(phosphor_metrics error_metrics.cpp vision_filter.cpp)
add_library(phosphor::metrics ALIAS phosphor_metrics)
target_link_libraries(phosphor_metrics PUBLIC phosphor::driver)
phosphor_target_defaults(phosphor_metrics)
# 17×17 filters over whole frames: worth vectorising in RelWithDebInfo too.
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(phosphor_metrics PRIVATE -O3)
endif()
