add_library(phosphor_sim
  display_model.cpp
  screen.cpp
  spot_profile.cpp
  persistence.cpp
  epaper.cpp
  screen_sequence.cpp
  usb/usb_device.cpp
  usb/fault_injector.cpp
  gud/gud_display.cpp
  bridge/in_process_link.cpp
  bridge/usbip_server.cpp
)
add_library(phosphor::sim ALIAS phosphor_sim)
target_link_libraries(phosphor_sim PUBLIC phosphor::driver phosphor::io PRIVATE PkgConfig::LZ4)
phosphor_target_defaults(phosphor_sim)

add_subdirectory(bridge)
add_subdirectory(hid)

# The live window for `phosphor view`, only where SDL2 is installed.
if(SDL2_FOUND)
  add_library(phosphor_sim_window window/screen_window.cpp)
  add_library(phosphor::sim_window ALIAS phosphor_sim_window)
  target_link_libraries(phosphor_sim_window PUBLIC phosphor::driver PRIVATE PkgConfig::SDL2)
  phosphor_target_defaults(phosphor_sim_window)
endif()
