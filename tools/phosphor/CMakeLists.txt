add_library(phosphor_cli pipeline.cpp)
add_library(phosphor::cli ALIAS phosphor_cli)
target_link_libraries(phosphor_cli PUBLIC phosphor::driver phosphor::io phosphor::sim phosphor::shade
  phosphor::quantize phosphor::metrics PRIVATE nlohmann_json::nlohmann_json)
phosphor_target_defaults(phosphor_cli)

add_executable(phosphor main.cpp)
target_link_libraries(phosphor PRIVATE phosphor::cli CLI11::CLI11)
phosphor_target_defaults(phosphor)
