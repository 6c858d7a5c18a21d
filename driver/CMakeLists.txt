add_library(phosphor_driver
  error.cpp
  limits.cpp
  level_table.cpp
  level_frame.cpp
  display_spec.cpp
  presets.cpp
  storage.cpp
  layout.cpp
  encode.cpp
  frame_pump.cpp
  protocol/gud.cpp
  protocol/gud_pixels.cpp
  protocol/usbip.cpp
  usb/gud_status.cpp
  usb/gud_host.cpp
  usb/gud_transport.cpp
  usb/libusb_error.cpp
  usb/libusb_link.cpp
)
add_library(phosphor::driver ALIAS phosphor_driver)
target_include_directories(phosphor_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(phosphor_driver PUBLIC Threads::Threads PRIVATE PkgConfig::LIBUSB PkgConfig::LZ4)
phosphor_target_defaults(phosphor_driver)
add_subdirectory(hid)
