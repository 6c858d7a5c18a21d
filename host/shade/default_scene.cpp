#include "host/shade/scene.h"

namespace phosphor::shade {

Scene default_scene() {
  Scene scene;
  scene.camera.eye = {0.0, 1.6, 4.2};
  scene.camera.target = {0.0, 0.8, 0.0};
  scene.camera.fov_y_degrees = 45.0;
  scene.ambient = Rgb{0.25};
  Material floor;
  floor.name = "floor";
  floor.kd = Rgb{0.6};
  Material sphere;
  sphere.name = "sphere";
  sphere.kd = Rgb{0.75};
  sphere.specular.constant = 0.5;
  sphere.exponent = 40.0;
  scene.materials = {floor, sphere};
  scene.lights = {point_light({2.5, 4.0, 3.0}, 3.5, 1.0)};
  scene.spheres = {Sphere{{0.0, 1.0, 0.0}, 1.0, 1, 0}};
  scene.planes = {Plane{{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 6.0, 0}};
  return scene;
}

}  // namespace phosphor::shade
