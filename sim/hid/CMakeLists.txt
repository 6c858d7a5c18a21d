add_library(phosphor_sim_hid hid_display_device.cpp hid_usb_display.cpp)
add_library(phosphor::sim_hid ALIAS phosphor_sim_hid)
target_link_libraries(phosphor_sim_hid PUBLIC phosphor::sim phosphor::hid_protocol)
phosphor_target_defaults(phosphor_sim_hid)
