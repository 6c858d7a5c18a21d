# Frames per second and CPU time per frame of the `usb` (GUD) and `hid` transports through
# the real libusb / hidapi-libusb on umockdev's emulated bus (run it with bench/usb/run.sh,
# which adds the preload).
add_executable(bench_usb_umockdev gud_umockdev_bench.cpp hid_umockdev_bench.cpp)
target_link_libraries(bench_usb_umockdev PRIVATE phosphor::sim phosphor::sim_umockdev phosphor::hid phosphor::sim_hid
  PkgConfig::HIDAPI benchmark::benchmark)
target_include_directories(bench_usb_umockdev PRIVATE ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(bench_usb_umockdev)
