#include "host/shade/raster.h"

#include <gtest/gtest.h>

#include <glm/mat4x4.hpp>

#include "host/shade/renderer.h"

namespace phosphor::shade {
namespace {

// Identity view-projection: NDC = world x,y in [-1,1], depth z mapped to [0,1].
Mesh quad(double z, int material, double x0, double x1) {
  Mesh m;
  m.material = material;
  m.positions = {{x0, -1, z}, {x1, -1, z}, {x1, 1, z}, {x0, 1, z}};
  m.normals.assign(4, {0, 0, 1});
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(Raster, NearerSurfaceWinsRegardlessOfDrawOrder) {
  for (bool near_first : {false, true}) {
    GBuffer g(8, 8);
    std::vector<Mesh> meshes{quad(0.5, 1, -1, 1), quad(-0.5, 2, -1, 0)};
    if (near_first) std::swap(meshes[0], meshes[1]);
    rasterize(meshes, glm::dmat4(1.0), g);
    EXPECT_EQ(g.material[g.index(1, 4)], 2) << "left half: the nearer quad";
    EXPECT_EQ(g.material[g.index(6, 4)], 1) << "right half: only the far quad";
    EXPECT_NEAR(g.depth[g.index(1, 4)], 0.25, 1e-6);
  }
}

TEST(Raster, SharedEdgesAreFilledExactlyOnce) {
  // The two triangles of a full-screen quad share its diagonal, which passes exactly
  // through the centres (i+0.5, i+0.5). Drawn apart, every pixel is covered by exactly one.
  Mesh q = quad(0.0, 1, -1, 1);
  Mesh a = q, b = q;
  a.indices = {0, 1, 2};
  b.indices = {0, 2, 3};
  GBuffer ga(16, 16), gb(16, 16);
  rasterize({a}, glm::dmat4(1.0), ga);
  rasterize({b}, glm::dmat4(1.0), gb);
  int diagonal_owned = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool in_a = ga.material[ga.index(x, y)] >= 0;
      const bool in_b = gb.material[gb.index(x, y)] >= 0;
      ASSERT_NE(in_a, in_b) << "pixel " << x << "," << y << " covered " << (in_a + in_b) << " times";
      diagonal_owned += (x + y == 15) && in_a;
    }
  }
  EXPECT_TRUE(diagonal_owned == 0 || diagonal_owned == 16) << "one triangle owns the whole shared edge";
}

TEST(Render, DefaultSceneLitSphereOverDarkBackground) {
  const Scene s = default_scene();
  const Frame<float> f = render(s, 160, 120);
  EXPECT_EQ(f.at(80, 2), 0.0f) << "sky is unlit background";
  EXPECT_GT(f.at(80, 45), 0.0f) << "sphere is lit";
  for (float v : f.samples()) ASSERT_TRUE(std::isfinite(v));
}

TEST(Render, RejectsBadCamera) {
  Scene s = default_scene();
  s.camera.near_plane = 0;
  EXPECT_THROW(render(s, 8, 8), Error);
}

}  // namespace
}  // namespace phosphor::shade
