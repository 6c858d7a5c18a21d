# HID Auxiliary Display support. The protocol half (descriptor parser, usage discovery,
# blit planning and packing) is pure code the simulator shares; the transport half talks
# to devices through hidapi-libusb (and libusb for the report descriptor, which hidapi
# 0.13 cannot fetch).
add_library(phosphor_hid_protocol
  report_descriptor.cpp
  report_bits.cpp
  auxdisplay_layout.cpp
  blit.cpp
)
add_library(phosphor::hid_protocol ALIAS phosphor_hid_protocol)
target_link_libraries(phosphor_hid_protocol PUBLIC phosphor::driver)
phosphor_target_defaults(phosphor_hid_protocol)

add_library(phosphor_hid usb_hid_interface.cpp hidapi_transport.cpp)
add_library(phosphor::hid ALIAS phosphor_hid)
target_link_libraries(phosphor_hid PUBLIC phosphor::hid_protocol PRIVATE PkgConfig::HIDAPI PkgConfig::LIBUSB)
phosphor_target_defaults(phosphor_hid)
