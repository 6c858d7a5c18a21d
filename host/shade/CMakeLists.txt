add_library(phosphor_shade
  default_scene.cpp
  lighting.cpp
  mesh.cpp
  raster.cpp
  renderer.cpp
  scene_json.cpp
)
add_library(phosphor::shade ALIAS phosphor_shade)
target_link_libraries(phosphor_shade PUBLIC phosphor::driver glm::glm PRIVATE nlohmann_json::nlohmann_json)
phosphor_target_defaults(phosphor_shade)
