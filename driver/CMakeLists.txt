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
)
add_library(phosphor::driver ALIAS phosphor_driver)
target_include_directories(phosphor_driver PUBLIC ${PROJECT_SOURCE_DIR})
phosphor_target_defaults(phosphor_driver)
add_subdirectory(hid)
