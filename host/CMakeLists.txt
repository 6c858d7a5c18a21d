add_subdirectory(shade)
add_subdirectory(quantize)
add_subdirectory(metrics)
