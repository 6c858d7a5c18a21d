# Frames per second and CPU time per frame of the `usb` transport through the real libusb
# on umockdev's emulated bus (run it with bench/usb/run.sh, which adds the preload).
add_executable(bench_gud_umockdev gud_umockdev_bench.cpp)
target_link_libraries(bench_gud_umockdev PRIVATE phosphor::sim phosphor::sim_umockdev benchmark::benchmark)
target_include_directories(bench_gud_umockdev PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(bench_gud_umockdev)
