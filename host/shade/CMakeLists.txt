add_library(phosphor_shade
  default_scene.cpp
  features.cpp
  kernel.cpp
  lighting.cpp
  mesh.cpp
  raster.cpp
  renderer.cpp
  scene_json.cpp
  scene_validate.cpp
  shadow_map.cpp
  shadow_pattern.cpp
  shadow_polyhedra.cpp
  texture.cpp
)
add_library(phosphor::shade ALIAS phosphor_shade)
target_link_libraries(phosphor_shade
  PUBLIC phosphor::driver glm::glm PRIVATE phosphor::io
  PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader Threads::Threads)
# Identical results between the specialised kernels and the all-features path need the
# same rounding in both: no fused multiply-add contraction, no fast-math reassociation.
# errno is never read: sqrt may be one instruction per register.
target_compile_options(phosphor_shade PRIVATE -ffp-contract=off -fno-math-errno)
# The shading kernels are the hot path even in Debug/sanitizer builds (tests render frames).
set_source_files_properties(renderer.cpp raster.cpp kernel.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O1>")
phosphor_target_defaults(phosphor_shade)
