#include "host/shade/scene.h"

namespace phosphor::shade {

Scene default_scene() {
  Scene scene;
  scene.camera.eye = {0.0, 1.6, 4.2};
  scene.camera.target = {0.0, 0.8, 0.0};
  scene.camera.fov_y_degrees = 45.0;
  scene.ambient = 0.25;
  scene.materials = {
      Material{"floor", 0.6, 0.0, 1.0},
      Material{"sphere", 0.75, 0.5, 40.0},
  };
  scene.lights = {PointLight{{2.5, 4.0, 3.0}, 3.5, 1.0}};
  scene.spheres = {Sphere{{0.0, 1.0, 0.0}, 1.0, 1}};
  scene.planes = {Plane{{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 6.0, 0}};
  return scene;
}

}  // namespace phosphor::shade
