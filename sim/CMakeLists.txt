add_library(phosphor_sim
  display_model.cpp
  screen.cpp
  usb/usb_device.cpp
)
add_library(phosphor::sim ALIAS phosphor_sim)
target_link_libraries(phosphor_sim PUBLIC phosphor::driver phosphor::io)
phosphor_target_defaults(phosphor_sim)

add_subdirectory(bridge)
add_subdirectory(hid)
