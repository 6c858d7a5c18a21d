phosphor_test(cli_test SOURCES demo_test.cpp presets_test.cpp
  LIBS phosphor::io phosphor::driver phosphor::sim nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE PHOSPHOR_BIN="$<TARGET_FILE:phosphor>")
add_dependencies(cli_test phosphor)
