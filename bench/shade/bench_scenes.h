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

// S2 of the reference setup (shading.md §1.4, glbench2 "TBSAF, 4 lights"): a plane and 9
// spheres (88k triangles) under 4 point sources I_p/(d+d0), Phong R·V with the stable cosⁿφ,
// a 512² pattern texture, Blinn bump mapping, one 2048² shadow map with 2×2 PCF and a slope
// bias (light 0), Fresnel w(θ), and a transparent sphere (9.8k triangles) blended last.
// docs/scene-format.md ("Benchmark scenes") lists where it differs from glbench2's scene.
shade::Scene reference_s2();
// The same geometry with none of those features, as the reference pairs it: no transparent
// sphere, one point light without shadows, constant w, no textures.
shade::Scene reference_s2_featureless();

}  // namespace phosphor::bench
