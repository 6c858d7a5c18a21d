#include "host/shade/scene_json.h"

#include <gtest/gtest.h>

#include "driver/error.h"

namespace phosphor::shade {
namespace {

TEST(SceneJson, ParsesEveryField) {
  const Scene s = parse_scene(R"({
    "camera": {"eye": [0, 2, 5], "target": [0, 0, 0], "fov_y_degrees": 50, "near": 0.5, "far": 50},
    "ambient": 0.2,
    "materials": [{"name": "shiny", "kd": 0.5, "specular": 0.7, "exponent": 64}],
    "lights": [{"type": "point", "position": [1, 2, 3], "intensity": 4, "d0": 0.5}],
    "spheres": [{"center": [0, 1, 0], "radius": 1, "material": "shiny"}],
    "planes": [{"normal": [0, 1, 0], "half_size": 3, "material": 0}]
  })", "test.json");
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 2, 5));
  EXPECT_EQ(s.camera.near_plane, 0.5);
  EXPECT_EQ(s.ambient, Rgb{0.2});
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].exponent, 64);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].d0, 0.5);
  EXPECT_EQ(s.spheres[0].material, 0);
  EXPECT_EQ(s.planes[0].half_size, 3);
}

void expect_error_mentions(const std::string& json, const std::string& needle) {
  try {
    parse_scene(json, "bad.json");
    ADD_FAILURE() << "parsed: " << json;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

TEST(SceneJson, ErrorsNameTheJsonPath) {
  expect_error_mentions("{", "not valid JSON");
  expect_error_mentions(R"({"spheres": [{"radius": -1}]})", "$.spheres[0].radius");
  expect_error_mentions(R"({"spheres": [{"center": [0, 1]}]})", "$.spheres[0].center");
  expect_error_mentions(R"({"lights": [{"intensity": "bright"}]})", "$.lights[0].intensity");
  expect_error_mentions(R"({"lihgts": []})", "$.lihgts");
  expect_error_mentions(R"({"spheres": [{"material": "gold"}]})", "no material named 'gold'");
  expect_error_mentions(R"({"camera": {"near": 0}})", "$.camera");
}

TEST(SceneJson, MissingFileIsAnIoError) {
  try {
    load_scene("/nonexistent/scene.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
  }
}

}  // namespace
}  // namespace phosphor::shade
