phosphor_test(driver_test
  SOURCES level_table_test.cpp encode_test.cpp level_frame_test.cpp storage_test.cpp layout_test.cpp presets_test.cpp colour_test.cpp
  LIBS phosphor::driver)
add_subdirectory(hid)
phosphor_test(driver_gud_test
  SOURCES protocol/gud_test.cpp protocol/usbip_test.cpp usb/gud_transport_test.cpp usb/udev_rule_test.cpp frame_pump_test.cpp
  LIBS phosphor::sim)
phosphor_umockdev_test(driver_gud_umockdev_test SOURCES usb/gud_umockdev_test.cpp LIBS phosphor::sim)
