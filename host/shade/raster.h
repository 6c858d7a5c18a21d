// Z-buffer rasterization into a visibility buffer: for every pixel the nearest
// triangle's id and its perspective-correct barycentrics, so shading runs once per
// visible pixel afterwards (deferred shading).
//
// Half-space (edge-function) rasterization in 64-bit fixed point with 8 sub-pixel bits
// and the top-left fill rule; triangles are set up and binned into 64×64 tiles by one
// thread per slice of the triangle list, then tiles are rasterized by the worker threads
// (each tile by one thread, so no locks on the buffer; bins keep submission order, so
// the result does not depend on the thread count). Depth is a "nearness" key that is
// affine in screen space: 1/w for perspective (reversed float depth, so precision does
// not bunch at the near plane) and 1 − z for orthographic views. Clipping is needed only
// at the near plane and at a guard band far outside the frame.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/mat4x4.hpp>
#include <memory>
#include <vector>

#include "host/shade/mesh.h"

namespace phosphor::shade {

inline constexpr uint32_t kNoTriangle = 0xffffffffu;
inline constexpr int kTileSize = 64;

enum class Projection { kPerspective, kOrthographic };

// Working memory of rasterize() (transformed vertices, triangle setups, tile bins), kept
// by a caller that draws many frames so each frame reuses it instead of page-faulting
// megabytes of fresh buffers in.
class RasterScratch {
 public:
  RasterScratch();
  ~RasterScratch();
  RasterScratch(const RasterScratch&) = delete;
  RasterScratch& operator=(const RasterScratch&) = delete;
  struct Buffers;
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

struct VisibilityBuffer {
  int width = 0;
  int height = 0;
  bool depth_only = false;
  std::vector<float> depth;        // nearness key, 0 = nothing drawn; greater is nearer
  std::vector<uint32_t> triangle;  // kNoTriangle where nothing was drawn
  std::vector<float> b1, b2;       // barycentric weights of the triangle's vertices 1 and 2

  // Sizes the buffer for the next rasterize(), which clears it (depth 0, no triangle) tile
  // by tile on its threads just before drawing each tile, so the clear is parallel and the
  // tile is in cache when it is drawn. Read it only after that rasterize().
  void reset(int w, int h, bool only_depth = false);
  bool pending_clear = false;
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
};

struct RasterJob {
  const Geometry* geometry = nullptr;
  const std::vector<uint32_t>* triangles = nullptr;  // which triangles, in order (required)
  glm::dmat4 view_projection{1.0};
  Projection projection = Projection::kPerspective;
  float min_key = 0.0f;         // fragments with a smaller key (beyond the far plane) are dropped
  bool cull_back_faces = false;  // of closed objects (their back faces are never seen)
  int threads = 1;
  RasterScratch* scratch = nullptr;  // optional: reused working memory
  bool simd = true;  // the AVX2 visibility loop where the CPU has it; false: the scalar loop it matches bit for bit
  // The scratch already holds the geometry's vertices transformed for this job: its previous
  // call drew the same (unchanged) geometry with the same view_projection, projection and
  // frame size (the transparent pass after the opaque one). The transform is then skipped;
  // if those do not match what the scratch holds, the vertices are transformed as usual.
  bool reuse_vertices = false;
};

// Depth-tested rasterization of the job's triangles into `out` (already reset).
void rasterize(const RasterJob& job, VisibilityBuffer& out);

// Every fragment of the job's triangles with depth tests but no depth writes: used for the
// depth-sorted transparent pass. Fragments beyond the far plane (job.min_key) are dropped,
// and with `nearer_than` (a buffer the same size, already drawn) so is every fragment that
// is not nearer than its depth at the fragment's pixel. Tiles run on the job's threads;
// visit(tile, fragments, count) receives all of a tile's fragments at once (tiles without
// any are not visited), tile in [0, tile_count(width, height)), one call per tile, so
// one thread at a time per tile. Within a tile, and so at every pixel, fragments come
// triangle by triangle in list order.
struct Fragment {
  int x, y;
  float key;
  uint32_t triangle;
  float b1, b2;
};
int tile_count(int width, int height);
using FragmentVisitor = std::function<void(int tile, const Fragment* fragments, size_t count)>;
void for_each_fragment(const RasterJob& job, int width, int height, const VisibilityBuffer* nearer_than,
                       const FragmentVisitor& visit);

// The camera's view-projection (OpenGL clip conventions) and the nearness key of its far plane.
glm::dmat4 view_projection(const Camera& camera, int width, int height);
float far_key(const Camera& camera);

// Runs fn(i) for i in [0, n) on up to `threads` threads (the calling one included).
void parallel_for(int n, int threads, const std::function<void(int)>& fn);

}  // namespace phosphor::shade
