add_library(phosphor_cli pipeline.cpp display_figures.cpp run_files.cpp report_runner.cpp report_files.cpp push_target.cpp)
add_library(phosphor::cli ALIAS phosphor_cli)
target_link_libraries(phosphor_cli PUBLIC phosphor::driver phosphor::io phosphor::sim phosphor::shade
  phosphor::quantize phosphor::metrics nlohmann_json::nlohmann_json)
phosphor_target_defaults(phosphor_cli)

# Commands register themselves through static objects, so they are compiled straight into
# the executable (a static library would drop them). A new command is a new file here.
file(GLOB PHOSPHOR_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(phosphor main.cpp command.cpp ${PHOSPHOR_COMMAND_SOURCES})
target_link_libraries(phosphor PRIVATE phosphor::cli phosphor::hid CLI11::CLI11)
phosphor_target_defaults(phosphor)
if(TARGET phosphor::sim_window)
  target_link_libraries(phosphor PRIVATE phosphor::sim_window)
  target_compile_definitions(phosphor PRIVATE PHOSPHOR_HAVE_SDL2=1)
endif()
