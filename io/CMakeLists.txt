add_library(phosphor_io image_io.cpp display_spec_json.cpp json_reader.cpp)
add_library(phosphor::io ALIAS phosphor_io)
target_link_libraries(phosphor_io PUBLIC phosphor::driver PUBLIC nlohmann_json::nlohmann_json PRIVATE PNG::PNG)
phosphor_target_defaults(phosphor_io)
