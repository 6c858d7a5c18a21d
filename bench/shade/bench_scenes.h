// The benchmark scenes, shared by the Google Benchmark program and the llvmpipe peer so
// both render exactly the same triangles, camera, lights and materials.
#pragma once

#include <string>

#include "host/shade/scene.h"

namespace phosphor::bench {

// S1 of the reference setup: one sphere (≈ `triangles` triangles) filling about 43 % of
// a 640×480 frame, one point light I_p/(d+d0), Phong specular R·V.
shade::Scene lit_sphere(int triangles);
// A scene that uses no optional stage: ambient + one point light, diffuse only, on the
// demo's sphere-on-plane.
shade::Scene featureless();
// docs/scenes/full.json (every feature), from the source tree.
shade::Scene full_features();

}  // namespace phosphor::bench
