# Google Benchmark programs and peer comparisons (-DPHOSPHOR_BUILD_BENCH=ON).
find_package(benchmark REQUIRED)
add_subdirectory(shade)
add_subdirectory(quantize)
add_subdirectory(usb)
