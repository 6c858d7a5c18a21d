phosphor_test(hid_protocol_test
  SOURCES report_descriptor_test.cpp report_bits_test.cpp auxdisplay_layout_test.cpp blit_test.cpp
  LIBS phosphor::hid_protocol)
phosphor_umockdev_test(hidapi_transport_test
  SOURCES hidapi_transport_test.cpp hidapi_fault_test.cpp
  LIBS phosphor::hid phosphor::sim_hid PkgConfig::HIDAPI)
