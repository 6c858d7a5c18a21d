phosphor_test(shade_test
  SOURCES lighting_test.cpp raster_test.cpp scene_json_test.cpp
  LIBS phosphor::shade)
phosphor_test(quantize_test
  SOURCES ordered_test.cpp cells_test.cpp error_diffusion_test.cpp quantizer_test.cpp
  LIBS phosphor::quantize)
phosphor_test(metrics_test SOURCES error_metrics_test.cpp LIBS phosphor::metrics)
