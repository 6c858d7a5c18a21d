# One way to run the phosphor command from a test (tests/cli/cli_runner.h).
add_library(phosphor_cli_runner STATIC cli_runner.cpp)
target_include_directories(phosphor_cli_runner PUBLIC ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(phosphor_cli_runner)

phosphor_test(cli_test SOURCES demo_test.cpp presets_test.cpp
  LIBS phosphor_cli_runner phosphor::io phosphor::driver phosphor::sim nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(cli_test phosphor)
# phosphor push / list devices through the real libusb on umockdev's emulated bus.
phosphor_umockdev_test(cli_push_usb_test SOURCES push_usb_test.cpp LIBS phosphor_cli_runner phosphor::io phosphor::sim)
target_compile_definitions(cli_push_usb_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(cli_push_usb_test phosphor)
phosphor_test(cli_serve_usbip_test SOURCES serve_usbip_test.cpp ../testing/usbip_client.cpp
  LIBS phosphor::io phosphor::sim)
target_compile_definitions(cli_serve_usbip_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(cli_serve_usbip_test phosphor)
phosphor_test(report_runner_test SOURCES report_runner_test.cpp
  LIBS phosphor::cli nlohmann_json::nlohmann_json)
phosphor_test(report_cli_test SOURCES report_test.cpp
  LIBS phosphor_cli_runner phosphor::cli phosphor::io phosphor::quantize nlohmann_json::nlohmann_json)
target_compile_definitions(report_cli_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(report_cli_test phosphor)
phosphor_test(quantize_pipeline_test SOURCES quantize_pipeline_test.cpp
  LIBS phosphor_cli_runner phosphor::cli phosphor::io nlohmann_json::nlohmann_json)
target_compile_definitions(quantize_pipeline_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(quantize_pipeline_test phosphor)

# The live window, tested under Xvfb where SDL2 and xvfb-run are installed
# (scripts/packages/display.txt).
find_program(XVFB_RUN xvfb-run)
if(TARGET phosphor::sim_window AND XVFB_RUN)
  phosphor_test(view_test SOURCES view_test.cpp LIBS phosphor_cli_runner phosphor::io)
  target_compile_definitions(view_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>"
    XVFB_RUN="${XVFB_RUN}" PHOSPHOR_SOURCE="${PROJECT_SOURCE_DIR}")
  add_dependencies(view_test phosphor)
endif()
# phosphor push --to hid / list devices through the real hidapi-libusb on umockdev's bus.
phosphor_umockdev_test(cli_push_hid_test SOURCES push_hid_test.cpp LIBS phosphor_cli_runner phosphor::io phosphor::sim phosphor::sim_hid)
target_compile_definitions(cli_push_hid_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(cli_push_hid_test phosphor)
