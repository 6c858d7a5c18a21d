add_library(phosphor_quantize
  ordered.cpp
  quantizer.cpp
)
add_library(phosphor::quantize ALIAS phosphor_quantize)
target_link_libraries(phosphor_quantize PUBLIC phosphor::driver)
phosphor_target_defaults(phosphor_quantize)
