#include "host/shade/raster.h"

#include <gtest/gtest.h>

#include <glm/mat4x4.hpp>

#include "driver/error.h"
#include "host/shade/renderer.h"

namespace phosphor::shade {
namespace {

// Orthographic identity view: NDC = world x, y in [-1, 1]; nearness = (1 − z)/2.
Mesh quad(double z, double x0, double x1) {
  Mesh m;
  m.positions = {{x0, -1, z}, {x1, -1, z}, {x1, 1, z}, {x0, 1, z}};
  m.normals.assign(4, {0, 0, 1});
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

std::vector<uint32_t> all_triangles(const Geometry& g) {
  std::vector<uint32_t> t(g.triangle_count());
  for (uint32_t i = 0; i < t.size(); ++i) t[i] = i;
  return t;
}

VisibilityBuffer draw(const RasterJob& job, int w, int h) {
  VisibilityBuffer vb;
  vb.reset(w, h);
  rasterize(job, vb);
  return vb;
}

VisibilityBuffer draw(const Geometry& g, int w, int h, int threads = 1, bool cull = false,
                      Projection proj = Projection::kOrthographic, glm::dmat4 vp = glm::dmat4(1.0), bool simd = true) {
  const std::vector<uint32_t> tris = all_triangles(g);
  RasterJob job;
  job.geometry = &g;
  job.triangles = &tris;
  job.view_projection = vp;
  job.projection = proj;
  job.threads = threads;
  job.cull_back_faces = cull;
  job.simd = simd;
  return draw(job, w, h);
}

TEST(Raster, NearerSurfaceWinsRegardlessOfDrawOrder) {
  for (bool near_first : {false, true}) {
    std::vector<Mesh> meshes{quad(0.5, -1, 1), quad(-0.5, -1, 0)};
    if (near_first) std::swap(meshes[0], meshes[1]);
    const Geometry g = geometry_of(meshes);
    const VisibilityBuffer vb = draw(g, 8, 8);
    const uint32_t near_object = near_first ? 0 : 1;
    EXPECT_EQ(g.triangle_object[vb.triangle[vb.index(1, 4)]], near_object) << "left half: the nearer quad";
    EXPECT_EQ(g.triangle_object[vb.triangle[vb.index(6, 4)]], 1 - near_object) << "right half: only the far quad";
    EXPECT_NEAR(vb.depth[vb.index(1, 4)], 0.75, 1e-6);
  }
}

TEST(Raster, SharedEdgesAreFilledExactlyOnce) {
  // The two triangles of a full-screen quad share its diagonal, which passes exactly
  // through pixel centres. Drawn apart, every pixel is covered by exactly one.
  Mesh a = quad(0.0, -1, 1), b = a;
  a.indices = {0, 1, 2};
  b.indices = {0, 2, 3};
  const VisibilityBuffer va = draw(geometry_of({a}), 16, 16), vb = draw(geometry_of({b}), 16, 16);
  int diagonal_owned = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const bool in_a = va.triangle[va.index(x, y)] != kNoTriangle;
      const bool in_b = vb.triangle[vb.index(x, y)] != kNoTriangle;
      ASSERT_NE(in_a, in_b) << "pixel " << x << "," << y << " covered " << (in_a + in_b) << " times";
      diagonal_owned += (x + y == 15) && in_a;
    }
  }
  EXPECT_TRUE(diagonal_owned == 0 || diagonal_owned == 16) << "one triangle owns the whole shared edge";
}

TEST(Raster, TopLeftRuleOwnsTopAndLeftEdges) {
  // A quad covering exactly pixel columns 2..5 and rows 2..5 of an 8×8 frame, with edges
  // through pixel centres' neighbours: x in [2, 6) px → NDC [-0.5, 0.5].
  Mesh m = quad(0.0, -0.5 + 1.0 / 8, 0.5 + 1.0 / 8);  // edges through centres of columns 2 and 6
  m.positions = {{-0.375, -0.375, 0}, {0.625, -0.375, 0}, {0.625, 0.625, 0}, {-0.375, 0.625, 0}};
  const VisibilityBuffer vb = draw(geometry_of({m}), 8, 8);
  // x edges at px 2.5 and 6.5 (centres of columns 2 and 6); y edges at px 1.5 and 5.5 (rows 1 and 5).
  EXPECT_NE(vb.triangle[vb.index(2, 3)], kNoTriangle) << "left edge is owned";
  EXPECT_EQ(vb.triangle[vb.index(6, 3)], kNoTriangle) << "right edge is not";
  EXPECT_NE(vb.triangle[vb.index(3, 1)], kNoTriangle) << "top edge is owned";
  EXPECT_EQ(vb.triangle[vb.index(3, 5)], kNoTriangle) << "bottom edge is not";
}

TEST(Raster, ThreadCountDoesNotChangeTheResult) {
  Scene s = default_scene();
  const Geometry g = build_geometry(s);
  const glm::dmat4 vp = view_projection(s.camera, 300, 200);
  const VisibilityBuffer one = draw(g, 300, 200, 1, true, Projection::kPerspective, vp);
  const VisibilityBuffer two = draw(g, 300, 200, 2, true, Projection::kPerspective, vp);
  EXPECT_EQ(one.triangle, two.triangle);
  EXPECT_EQ(one.depth, two.depth);
  EXPECT_EQ(one.b1, two.b1);
}

TEST(Raster, SimdLoopMatchesTheScalarLoopBitForBit) {
  // Big triangles (the floor, clipped at the near plane and the guard band), small ones
  // (a finely tessellated sphere), and random slivers far beyond the frame, on a frame whose
  // width is no multiple of the four-pixel groups.
  Scene s = default_scene();
  s.spheres[0].triangles = 20000;
  s.planes[0].half_size = 400.0;
  Mesh slivers;
  uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int t = 0; t < 300; ++t) {
    for (int k = 0; k < 3; ++k) {
      slivers.positions.push_back({(next() - 0.5) * (t < 50 ? 400.0 : 6.0), next() * 3.0, (next() - 0.5) * 6.0});
      slivers.normals.push_back({0, 1, 0});
      slivers.indices.push_back(static_cast<uint32_t>(slivers.positions.size() - 1));
    }
  }
  const Geometry g = build_geometry(s);
  const Geometry extra = geometry_of({slivers});
  for (const Camera& cam : {s.camera, Camera{{0.0, 0.3, 2.5}, {0.0, 0.2, 0.0}, {0, 1, 0}, 70.0, 0.05, 500.0}}) {
    for (const Geometry* geo : std::vector<const Geometry*>{&g, &extra}) {
      const int w = 203, h = 131;
      const glm::dmat4 vp = view_projection(cam, w, h);
      const VisibilityBuffer a = draw(*geo, w, h, 2, true, Projection::kPerspective, vp, true);
      const VisibilityBuffer b = draw(*geo, w, h, 2, true, Projection::kPerspective, vp, false);
      ASSERT_EQ(a.triangle, b.triangle);
      ASSERT_EQ(a.depth, b.depth);
      size_t drawn = 0;
      for (size_t i = 0; i < a.triangle.size(); ++i) {
        if (a.triangle[i] == kNoTriangle) continue;
        ++drawn;
        ASSERT_EQ(a.b1[i], b.b1[i]) << "pixel " << i;
        ASSERT_EQ(a.b2[i], b.b2[i]) << "pixel " << i;
      }
      EXPECT_GT(drawn, static_cast<size_t>(w * h / 10));
    }
  }
}

TEST(Raster, BarycentricsAreInsideTheTriangle) {
  Scene s = default_scene();
  const Geometry g = build_geometry(s);
  const VisibilityBuffer vb = draw(g, 160, 120, 2, true, Projection::kPerspective, view_projection(s.camera, 160, 120));
  int covered = 0;
  for (size_t i = 0; i < vb.triangle.size(); ++i) {
    if (vb.triangle[i] == kNoTriangle) continue;
    ++covered;
    ASSERT_GE(vb.b1[i], -1e-3f);
    ASSERT_GE(vb.b2[i], -1e-3f);
    ASSERT_LE(vb.b1[i] + vb.b2[i], 1.0f + 1e-3f);
  }
  EXPECT_GT(covered, 160 * 120 / 2);
}

TEST(Raster, ClosedBackFacesAreCulledOpenOnesKept) {
  Scene s;
  s.camera.eye = {0, 0, 3};
  s.camera.target = {0, 0, 0};
  const glm::dmat4 vp = view_projection(s.camera, 32, 32);
  const Geometry g = geometry_of({tessellate(Sphere{{0, 0, 0}, 0.5, 0, 200})});
  const VisibilityBuffer culled = draw(g, 32, 32, 1, true, Projection::kPerspective, vp);
  const VisibilityBuffer kept = draw(g, 32, 32, 1, false, Projection::kPerspective, vp);
  ASSERT_NE(culled.triangle[culled.index(16, 16)], kNoTriangle) << "front faces survive culling";
  EXPECT_EQ(culled.depth[culled.index(16, 16)], kept.depth[kept.index(16, 16)]) << "the nearest surface is a front face";
  int drawn_culled = 0, drawn_kept = 0;
  const std::vector<uint32_t> tris = all_triangles(g);
  RasterJob job;
  job.geometry = &g;
  job.triangles = &tris;
  job.view_projection = vp;
  for (bool cull : {true, false}) {
    job.cull_back_faces = cull;
    for_each_fragment(job, 32, 32, nullptr, [&](int, const Fragment*, size_t n) { (cull ? drawn_culled : drawn_kept) += static_cast<int>(n); });
  }
  EXPECT_LT(drawn_culled * 1.8, drawn_kept) << "about half the fragments (the far side) are culled";
}

// Every fragment of the job, tile by tile, with their tiles.
std::vector<std::pair<int, Fragment>> fragments_of(const RasterJob& job, int w, int h, const VisibilityBuffer* nearer_than) {
  std::vector<std::vector<Fragment>> per_tile(tile_count(w, h));
  std::vector<int> visits(per_tile.size(), 0);
  for_each_fragment(job, w, h, nearer_than, [&](int tile, const Fragment* f, size_t n) {
    ++visits[tile];
    per_tile[tile].assign(f, f + n);
  });
  std::vector<std::pair<int, Fragment>> all;
  for (size_t t = 0; t < per_tile.size(); ++t) {
    EXPECT_LE(visits[t], 1) << "tile " << t << " is visited once";
    EXPECT_EQ(visits[t] == 1, !per_tile[t].empty()) << "tile " << t << ": visited only with fragments";
    for (const Fragment& f : per_tile[t]) all.push_back({static_cast<int>(t), f});
  }
  return all;
}

TEST(Raster, DepthTestedFragmentsAreTheOnesInFrontOfTheBuffer) {
  // A sphere half sunk into a wall: its fragments nearer than the wall's depth are exactly
  // the unfiltered fragments that pass that test, in the same order and bit for bit.
  Scene s;
  s.camera.eye = {0.3, 0.2, 3};
  s.camera.target = {0, 0, 0};
  const int w = 150, h = 110;
  const glm::dmat4 vp = view_projection(s.camera, w, h);
  const Geometry wall = geometry_of({tessellate(Plane{{0, 0, 0}, {0, 0, 1}, 3.0, 0})});
  const VisibilityBuffer opaque = draw(wall, w, h, 2, false, Projection::kPerspective, vp);
  const Geometry g = geometry_of({tessellate(Sphere{{0, 0, 0}, 0.8, 0, 800})});
  const std::vector<uint32_t> tris = all_triangles(g);
  RasterJob job;
  job.geometry = &g;
  job.triangles = &tris;
  job.view_projection = vp;
  job.threads = 2;
  const auto all = fragments_of(job, w, h, nullptr);
  const auto tested = fragments_of(job, w, h, &opaque);
  std::vector<std::pair<int, Fragment>> expected;
  const int tiles_x = (w + kTileSize - 1) / kTileSize;
  for (const auto& [tile, f] : all) {
    EXPECT_EQ(tile, (f.y / kTileSize) * tiles_x + f.x / kTileSize);
    if (f.key > opaque.depth[opaque.index(f.x, f.y)]) expected.push_back({tile, f});
  }
  ASSERT_GT(expected.size(), 1000u);
  ASSERT_LT(expected.size() * 1.5, all.size()) << "the wall hides the sphere's back half";
  ASSERT_EQ(tested.size(), expected.size());
  for (size_t i = 0; i < tested.size(); ++i) {
    const Fragment &a = tested[i].second, &b = expected[i].second;
    ASSERT_EQ(tested[i].first, expected[i].first);
    ASSERT_TRUE(a.x == b.x && a.y == b.y && a.triangle == b.triangle) << "fragment " << i;
    ASSERT_TRUE(a.key == b.key && a.b1 == b.b1 && a.b2 == b.b2) << "fragment " << i;
  }
  VisibilityBuffer smaller;
  smaller.reset(w - 1, h);
  EXPECT_THROW(fragments_of(job, w, h, &smaller), Error) << "a depth buffer of another size";
}

TEST(Raster, ReusedVerticesGiveTheSameBufferAndAreRedoneForAnotherView) {
  // Reuse asked for with a matching transform skips it; with another view or size the
  // scratch's vertices are stale and must be transformed again, as if reuse were not asked.
  Scene s = default_scene();
  const Geometry g = build_geometry(s);
  const std::vector<uint32_t> tris = all_triangles(g);
  RasterScratch scratch;
  RasterJob job;
  job.geometry = &g;
  job.triangles = &tris;
  job.threads = 2;
  job.cull_back_faces = true;
  job.scratch = &scratch;
  auto frame = [&](const glm::dmat4& vp, int w, int h, bool reuse) {
    job.view_projection = vp;
    job.reuse_vertices = reuse;
    return draw(job, w, h);
  };
  Camera moved = s.camera;
  moved.eye += glm::dvec3{0.4, -0.2, 0.3};
  const glm::dmat4 vp = view_projection(s.camera, 120, 90), vp_moved = view_projection(moved, 120, 90);
  const VisibilityBuffer first = frame(vp, 120, 90, false);
  const VisibilityBuffer again = frame(vp, 120, 90, true);
  EXPECT_EQ(first.depth, again.depth);
  EXPECT_EQ(first.triangle, again.triangle);
  const VisibilityBuffer fresh_moved = draw(g, 120, 90, 1, true, Projection::kPerspective, vp_moved);
  const VisibilityBuffer reused_moved = frame(vp_moved, 120, 90, true);
  ASSERT_NE(fresh_moved.depth, first.depth);
  EXPECT_EQ(reused_moved.depth, fresh_moved.depth) << "another view: transformed again";
  EXPECT_EQ(reused_moved.triangle, fresh_moved.triangle);
  const VisibilityBuffer fresh_wide = draw(g, 160, 90, 1, true, Projection::kPerspective, vp_moved);
  const VisibilityBuffer reused_wide = frame(vp_moved, 160, 90, true);  // the same matrix at another frame size
  EXPECT_EQ(reused_wide.depth, fresh_wide.depth) << "another size: transformed again";
}

TEST(Raster, TrianglesThroughTheEyePlaneAreClipped) {
  // A floor running from behind the camera to the horizon: must draw the visible part only.
  Scene s;
  s.camera.eye = {0, 1, 0};
  s.camera.target = {0, 1, -1};
  Mesh floor = tessellate(Plane{{0, 0, 0}, {0, 1, 0}, 50.0, 0});
  const Geometry g = geometry_of({floor});
  const VisibilityBuffer vb = draw(g, 64, 48, 1, false, Projection::kPerspective, view_projection(s.camera, 64, 48));
  EXPECT_EQ(vb.triangle[vb.index(32, 5)], kNoTriangle) << "sky";
  EXPECT_NE(vb.triangle[vb.index(32, 45)], kNoTriangle) << "floor just below the eye";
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
