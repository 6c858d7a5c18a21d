phosphor_test(sim_hid_test SOURCES hid_display_device_test.cpp hid_usb_display_test.cpp LIBS phosphor::sim_hid)
