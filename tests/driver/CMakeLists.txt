phosphor_test(driver_test
  SOURCES level_table_test.cpp encode_test.cpp level_frame_test.cpp storage_test.cpp layout_test.cpp presets_test.cpp
  LIBS phosphor::driver)
add_subdirectory(hid)
