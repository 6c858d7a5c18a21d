#include "bench/shade/bench_scenes.h"

#include "host/shade/scene_json.h"

namespace phosphor::bench {

shade::Scene lit_sphere(int triangles) {
  shade::Scene s;
  s.camera.eye = {0, 0, 3.2};
  s.camera.target = {0, 0, 0};
  s.camera.fov_y_degrees = 45;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 20;
  s.ambient = shade::Rgb{0.15};
  shade::Material m;
  m.name = "sphere";
  m.kd = {0.7, 0.3, 0.2};
  m.specular.constant = 0.5;
  m.exponent = 40;
  s.materials = {m};
  s.lights = {shade::point_light({2, 2, 4.2}, 3.0, 0.5)};
  s.spheres = {shade::Sphere{{0, 0, 0}, 1.0, 0, triangles}};
  return s;
}

shade::Scene featureless() {
  shade::Scene s = shade::default_scene();
  for (auto& m : s.materials) m.specular.constant = 0.0;
  return s;
}

shade::Scene full_features() { return shade::load_scene(std::string(PHOSPHOR_SOURCE_DIR) + "/docs/scenes/full.json"); }

}  // namespace phosphor::bench
