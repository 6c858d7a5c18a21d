// Scene → linear-intensity frame: tessellate, rasterize into a visibility buffer, shade
// each visible pixel once with a kernel compiled for the scene's feature set, then blend
// the depth-sorted transparent surfaces over it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "driver/frame.h"
#include "host/shade/features.h"
#include "host/shade/scene.h"
#include "host/shade/scene_validate.h"

namespace phosphor::shade {

struct RenderOptions {
  bool colour = false;              // 3 channels (r, g, b); otherwise 1 channel of luminance
  bool force_all_features = false;  // run every stage (the uber path), for checks and benchmarks
  int threads = 0;                  // 0: every hardware thread
};

// One step of a frame, for report.json: ran or skipped, time, and why.
struct RenderStage {
  std::string name;
  bool ran = false;
  double milliseconds = 0.0;
  std::string note;
};

struct RenderStats {
  uint32_t features = 0;         // what the scene uses (features.h)
  uint32_t kernel = 0;           // the kernel variant that ran (its feature bits)
  size_t triangles = 0;
  size_t shaded_pixels = 0;
  size_t transparent_fragments = 0;
  size_t replaced_nonfinite = 0;  // shader results that were NaN/inf or ≥ FLT_MAX (set to 0 or FLT_MAX)
  std::vector<RenderStage> stages;
};

// Holds a scene's geometry and its view-independent shadow data (shadow maps, shadow
// polyhedra, shadow patterns) across frames: moving the camera reuses all of it.
class Renderer {
 public:
  explicit Renderer(Scene scene);  // validates; throws Error(kInvalidInput)
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const Scene& scene() const { return scene_; }
  void set_camera(const Camera& camera);  // validates the camera
  Frame<float> render(int width, int height, const RenderOptions& options = {}, RenderStats* stats = nullptr);
  // The same frame written into `frame`: when it already has this size and channel count
  // its storage is reused (cleared, not reallocated), so a caller drawing frame after frame
  // allocates nothing and takes no page faults for a fresh image each time. Otherwise it is
  // resized. Output is identical to render().
  void render_into(Frame<float>& frame, int width, int height, const RenderOptions& options = {},
                   RenderStats* stats = nullptr);

 private:
  struct Cache;
  Scene scene_;
  std::unique_ptr<Cache> cache_;
};

// One frame of the scene, 1 channel of luminance.
Frame<float> render(const Scene& scene, int width, int height);
Frame<float> render(const Scene& scene, int width, int height, const RenderOptions& options,
                    RenderStats* stats);

}  // namespace phosphor::shade
