add_library(phosphor_metrics error_metrics.cpp)
add_library(phosphor::metrics ALIAS phosphor_metrics)
target_link_libraries(phosphor_metrics PUBLIC phosphor::driver)
phosphor_target_defaults(phosphor_metrics)
