phosphor_test(shade_test
  SOURCES lighting_test.cpp raster_test.cpp renderer_test.cpp scene_json_test.cpp shadow_lanes_test.cpp simd_math_test.cpp texture_test.cpp
  LIBS phosphor::shade)
phosphor_test(quantize_test
  SOURCES ordered_test.cpp cells_test.cpp error_diffusion_test.cpp quantizer_test.cpp dbs_test.cpp
    variable_diffusion_test.cpp ordered_packed_test.cpp blue_noise_test.cpp
  LIBS phosphor::quantize)
phosphor_test(metrics_test SOURCES error_metrics_test.cpp fourier_test.cpp vision_filter_test.cpp LIBS phosphor::metrics)
