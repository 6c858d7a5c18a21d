phosphor_test(sim_test SOURCES display_model_test.cpp screen_test.cpp usb/usb_device_test.cpp
  spot_profile_test.cpp persistence_test.cpp epaper_test.cpp
  LIBS phosphor::sim)
phosphor_umockdev_test(sim_umockdev_bridge_test SOURCES bridge/umockdev_bridge_test.cpp)
add_subdirectory(hid)
phosphor_test(sim_usbip_test SOURCES bridge/usbip_server_test.cpp ../testing/usbip_client.cpp LIBS phosphor::sim)
