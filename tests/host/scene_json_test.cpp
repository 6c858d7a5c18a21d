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

TEST(SceneJson, ParsesLightsTexturesAndMaterials) {
  const Scene s = parse_scene(R"({
    "ambient": [0.1, 0.2, 0.3],
    "textures": [{"name": "c", "checker": {"size": 8, "squares": 2}},
                 {"name": "a", "width": 2, "height": 1, "channels": 3, "data": [1, 0, 0, 0, 1, 0]}],
    "materials": [{"name": "m", "kd": [0.5, 0.4, 0.3], "specular": {"table": [[0, 0.1], [90, 1]]}, "exponent": 1e6,
                   "pattern": {"texture": "a", "mapping": {"type": "spherical", "origin": [0, 1, 0]}},
                   "bump": {"texture": 0, "height": 0.02, "mapping": {"type": "cylindrical"}},
                   "transparency": {"r": 0.4, "refraction_shift": 0.01}},
                  {"name": "f", "specular": {"fresnel": {"ior": 1.33}}}],
    "lights": [{"type": "directional", "direction": [0, -1, 0], "shadow": "map"},
               {"type": "rectangle", "position": [0, 3, 0], "samples": 9, "sampling": "hammersley", "shadow": "pattern"},
               {"type": "disc", "radius": 0.2, "shadow": "polyhedra"},
               {"type": "sphere", "radius": 0.3},
               {"type": "ambient", "intensity": 0.05}],
    "boxes": [{"min": [0, 0, 0], "max": [1, 1, 1], "material": "f"}]
  })", "t.json");
  EXPECT_NEAR(s.ambient.r, 0.15, 1e-12);
  EXPECT_NEAR(s.ambient.g, 0.25, 1e-12);
  EXPECT_NEAR(s.ambient.b, 0.35, 1e-12);
  ASSERT_EQ(s.textures.size(), 2u);
  EXPECT_EQ(s.textures[0].texels.size(), 64u);
  EXPECT_EQ(s.materials[0].specular.kind, SpecularCurve::Kind::kTable);
  EXPECT_EQ(s.materials[0].pattern.texture, 1);
  EXPECT_EQ(s.materials[0].pattern.mapping.kind, Mapping::Kind::kSpherical);
  EXPECT_EQ(s.materials[0].bump_height, 0.02);
  EXPECT_TRUE(s.materials[0].transparent);
  EXPECT_EQ(s.materials[0].r, 0.4);
  EXPECT_EQ(s.materials[1].specular.kind, SpecularCurve::Kind::kFresnel);
  ASSERT_EQ(s.lights.size(), 4u);
  EXPECT_EQ(s.lights[0].kind, Light::Kind::kDirectional);
  EXPECT_EQ(s.lights[1].sampling, Sampling::kHammersley);
  EXPECT_EQ(s.lights[2].shadow, ShadowKind::kPolyhedra);
  EXPECT_EQ(s.lights[3].kind, Light::Kind::kSphere);
  EXPECT_EQ(s.boxes.size(), 1u);
}

TEST(SceneJson, NewFieldsErrorsNameThePathAndTheFix) {
  expect_error_mentions(R"({"textures": [{"width": 2, "height": 2, "data": [1, 2, 3]}]})", "$.textures[0].data");
  expect_error_mentions(R"({"textures": [{"width": 100000, "height": 100000, "data": []}]})", "$.textures[0].width");
  expect_error_mentions(R"({"lights": [{"shadow": "soft"}]})", "use none, map, polyhedra or pattern");
  expect_error_mentions(R"({"lights": [{"type": "rectangle", "shadow": "map"}]})", "use \"polyhedra\" or \"pattern\"");
  expect_error_mentions(R"({"lights": [{"type": "laser"}]})", "$.lights[0].type");
  expect_error_mentions(R"({"lights": [{"type": "disc", "samples": 100000}]})", "$.lights[0].samples");
  expect_error_mentions(R"({"materials": [{"kd": -1}]})", "$.materials[0].kd");
  expect_error_mentions(R"({"materials": [{"exponent": 1e300}]})", "$.materials[0].exponent");
  expect_error_mentions(R"({"materials": [{"specular": {"table": [[10, 1], [5, 1]]}}]})", "angles must increase");
  expect_error_mentions(R"({"materials": [{"pattern": {"texture": "nope"}}]})", "no texture named 'nope'");
  expect_error_mentions(R"({"materials": [{"pattern": {"texture": 0}}], "textures": []})", "$.materials[0].pattern.texture");
  expect_error_mentions(R"({"lights": [{"intensity": 1e400}]})", "must fit a double");
  expect_error_mentions(R"({"lights": [{"intensity": 1e31}]})", "$.lights[0].intensity");
  expect_error_mentions(R"({"boxes": [{"min": [0, 0, 0], "max": [1, 0, 1]}]})", "$.boxes[0].max");
  expect_error_mentions(R"({"spheres": [{"triangles": 1000000000}]})", "$.spheres[0].triangles");
  expect_error_mentions(R"({"meshes": [{"scale": 2}]})", "$.meshes[0].obj");
  expect_error_mentions(R"({"camera": {"eye": [0, 0, 1e13]}})", "$.camera.eye[2]");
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
