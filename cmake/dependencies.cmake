# Every dependency comes from a Debian package (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-libusb)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
if(PHOSPHOR_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(PHOSPHOR_BUILD_TESTS OR PHOSPHOR_BUILD_BENCH)
  # The umockdev bridge (sim/bridge) lets the real libusb/hidapi-libusb run against the
  # simulated devices; tests and benchmarks need it, so it is REQUIRED there (no skipping).
  pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET umockdev-1.0)
endif()
find_package(tinyobjloader REQUIRED)
# Optional: the live SDL2 window of `phosphor view` (scripts/packages/display.txt).
pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
