// Scene files: the documented JSON format (docs/scene-format.md) to a Scene.
#pragma once

#include <string>

#include "host/shade/scene.h"

namespace phosphor::shade {

inline constexpr size_t kMaxSceneFileBytes = 64u << 20;
inline constexpr size_t kMaxSceneObjects = 100000;

// Errors name the file, the JSON path of the bad value and the fix.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& json_text, const std::string& source_name);

}  // namespace phosphor::shade
