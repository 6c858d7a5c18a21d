#include "host/shade/renderer.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>
#include <thread>
#include <type_traits>
#include <utility>

#include "driver/error.h"
#include "host/shade/kernel.h"
#include "host/shade/lighting.h"
#include "host/shade/mesh.h"
#include "host/shade/raster.h"
#include "host/shade/shadow_map.h"
#include "host/shade/shadow_pattern.h"
#include "host/shade/shadow_polyhedra.h"
#include "host/shade/texture.h"

namespace phosphor::shade {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// A shader result as a stored sample: NaN → 0, beyond float range → FLT_MAX; counted.
inline float store(double v, size_t& replaced) {
  if (v >= 0.0 && v < static_cast<double>(FLT_MAX)) return static_cast<float>(v);
  ++replaced;
  return v > 0.0 ? FLT_MAX : 0.0f;  // NaN and negatives (impossible by construction) become 0
}

// Stores a shaded value at a pixel's samples (`channels` of them: 3 for RGB, 1 for grey).
template <typename C>
inline void write_pixel(float* pixel, int channels, const C& value, size_t& replaced) {
  if (channels == 3) {
    if constexpr (std::is_same_v<C, Rgb>) {
      for (int c = 0; c < 3; ++c) pixel[c] = store(value[c], replaced);
    } else {
      const float s = store(value, replaced);
      for (int c = 0; c < 3; ++c) pixel[c] = s;
    }
  } else {
    if constexpr (std::is_same_v<C, Rgb>) pixel[0] = store(luminance(value), replaced);
    else pixel[0] = store(value, replaced);
  }
}

struct ShadeJob {
  const Prepared* scene;
  const VisibilityBuffer* vb;
  Frame<float>* out;  // the visibility buffer's size
  int threads;
};

struct ShadeCounts {
  size_t replaced = 0;  // non-finite or out-of-range results stored as 0 or FLT_MAX
  size_t shaded = 0;    // pixels with a visible surface
};

template <uint32_t F>
ShadeCounts shade_frame(const ShadeJob& job) {
  const VisibilityBuffer& vb = *job.vb;
  const Prepared& sc = *job.scene;
  constexpr int kRows = 8;
  const int chunks = (vb.height + kRows - 1) / kRows;
  std::vector<ShadeCounts> counts(chunks);
  const int channels = job.out->channels();
  float* const samples = job.out->samples().data();  // pixel i's samples at i·channels: same layout as vb
  parallel_for(chunks, job.threads, [&](int c) {
    ShadeCounts count;  // on this thread's stack: chunks side by side in `counts` share cache lines
    auto shader = batch_shader<F>(sc, [&](size_t i, const simd::V* out, int lane, const glm::dvec3&) {
      float* const pixel = samples + i * channels;
      if constexpr ((F & kColour) != 0) write_pixel(pixel, channels, Rgb{out[0][lane], out[1][lane], out[2][lane]}, count.replaced);
      else write_pixel(pixel, channels, out[0][lane], count.replaced);
    });
    const size_t i0 = vb.index(0, c * kRows), i1 = vb.index(0, std::min(vb.height, (c + 1) * kRows));
    for (size_t i = i0; i < i1; ++i) {
      const uint32_t tri = vb.triangle[i];
      if (tri == kNoTriangle) {
        // Background: no light reaches the eye (the frame may hold an older image). Stores
        // of a known count: std::fill_n of a run-time count calls memset per pixel.
        float* const pixel = samples + i * channels;
        if (channels == 3) pixel[0] = pixel[1] = pixel[2] = 0.0f;
        else pixel[0] = 0.0f;
        continue;
      }
      ++count.shaded;
      shader.add(tri, vb.b1[i], vb.b2[i], i);
    }
    shader.finish();
    counts[c] = count;
  });
  ShadeCounts total;
  for (const ShadeCounts& c : counts) {
    total.replaced += c.replaced;
    total.shaded += c.shaded;
  }
  return total;
}

// A transparent fragment in front of the opaque surface at its pixel, waiting to be shaded.
struct TransparentFragment {
  uint32_t pixel;  // y·width + x
  uint32_t triangle;
  float b1, b2;
};
constexpr uint32_t kOwnPixel = 0xffffffffu;  // I_b is what the pixel holds so far (no refraction shift)

// Working memory of the transparent pass, kept by the Renderer across frames.
struct TransparentScratch {
  std::vector<std::pair<double, uint32_t>> order;           // depth-sort keys and list positions
  std::vector<uint32_t> sorted;                             // triangles, farthest first
  std::vector<std::vector<TransparentFragment>> per_tile;  // each tile's fragments in blend order
  std::vector<size_t> tile_start;                           // per tile: its first fragment's number, plus the end
  std::vector<Rgb> colour;                                  // I_t per fragment number (grey kernels use .r)
  std::vector<uint32_t> source;                             // pixel I_b comes from, or kOwnPixel
  Frame<float> behind;                                      // the opaque image, for shifted paths
};

struct BlendJob {
  const Prepared* scene;
  const VisibilityBuffer* vb;
  const RasterJob* raster;
  Frame<float>* out;
  glm::dvec3 right, up;
  TransparentScratch* scratch;
};

// The depth-sorted transparent pass: I = r·I_t + (1 − r)·I_b, back to front. Three steps, so
// that the costly one balances across threads however few tiles the transparent surfaces
// cover: collect the visible fragments per tile (in blend order), shade all of them in
// even chunks of the fragments numbered tile after tile, then blend each tile's fragments
// in order (tiles own their pixels).
template <uint32_t F>
size_t blend_transparent(const BlendJob& job, size_t& fragments) {
  Frame<float>& out = *job.out;
  TransparentScratch& ts = *job.scratch;
  bool shifts = false;
  for (const PreparedMaterial& m : job.scene->materials) shifts = shifts || m.refraction_shift != 0.0;
  if (shifts) ts.behind = out;  // opaque image: what a shifted (refracted) path sees
  const int tiles = tile_count(out.width(), out.height());
  const VisibilityBuffer& vb = *job.vb;

  ts.per_tile.resize(tiles);
  for (auto& t : ts.per_tile) t.clear();
  // The opaque surfaces' depth hides what is behind them.
  for_each_fragment(*job.raster, out.width(), out.height(), &vb, [&](int t, const Fragment* f, size_t count) {
    std::vector<TransparentFragment>& list = ts.per_tile[t];
    list.resize(count);
    for (size_t k = 0; k < count; ++k) list[k] = {static_cast<uint32_t>(vb.index(f[k].x, f[k].y)), f[k].triangle, f[k].b1, f[k].b2};
  });
  ts.tile_start.assign(tiles + 1, 0);
  for (int t = 0; t < tiles; ++t) ts.tile_start[t + 1] = ts.tile_start[t] + ts.per_tile[t].size();
  const size_t n = ts.tile_start[tiles];
  ts.colour.resize(n);
  ts.source.resize(n);

  // Fragment number j is fragment j − tile_start[t] of the tile t holding it.
  auto tile_of = [&](size_t j) {
    return static_cast<int>(std::upper_bound(ts.tile_start.begin(), ts.tile_start.end(), j) - ts.tile_start.begin()) - 1;
  };
  auto fragment = [&](size_t j) -> const TransparentFragment& {
    const int t = tile_of(j);
    return ts.per_tile[t][j - ts.tile_start[t]];
  };
  const int threads = job.raster->threads;
  constexpr size_t kChunk = 512;
  parallel_for(static_cast<int>((n + kChunk - 1) / kChunk), threads, [&](int c) {
    const size_t j0 = c * kChunk, j1 = std::min(n, j0 + kChunk);
    auto shader = batch_shader<F>(*job.scene, [&](size_t j, const simd::V* it, int lane, const glm::dvec3& normal) {
      if constexpr ((F & kColour) != 0) ts.colour[j] = Rgb{it[0][lane], it[1][lane], it[2][lane]};
      else ts.colour[j].r = it[0][lane];
      ts.source[j] = kOwnPixel;
      if (!shifts) return;
      const TransparentFragment& f = fragment(j);
      const PreparedMaterial& m = job.scene->materials[material_of(*job.scene, f.triangle)];
      if (m.refraction_shift != 0.0) {
        const int x = static_cast<int>(f.pixel % out.width()), y = static_cast<int>(f.pixel / out.width());
        const double h = out.height();
        const int bx = std::clamp(static_cast<int>(std::lround(x + m.refraction_shift * h * glm::dot(normal, job.right))), 0, out.width() - 1);
        const int by = std::clamp(static_cast<int>(std::lround(y - m.refraction_shift * h * glm::dot(normal, job.up))), 0, out.height() - 1);
        ts.source[j] = static_cast<uint32_t>(vb.index(bx, by));
      }
    });
    int t = tile_of(j0);
    for (size_t j = j0; j < j1; ++j) {
      while (j >= ts.tile_start[t + 1]) ++t;
      const TransparentFragment& f = ts.per_tile[t][j - ts.tile_start[t]];
      shader.add(f.triangle, f.b1, f.b2, j);
    }
    shader.finish();
  });

  std::vector<size_t> replaced(tiles, 0);
  const int channels = out.channels();
  float* const dst = out.samples().data();
  const float* const behind = ts.behind.samples().data();
  parallel_for(tiles, threads, [&](int t) {
    const std::vector<TransparentFragment>& list = ts.per_tile[t];
    size_t tile_replaced = 0;
    for (size_t k = 0; k < list.size(); ++k) {
      const TransparentFragment& f = list[k];
      const size_t j = ts.tile_start[t] + k;
      const double r = job.scene->materials[material_of(*job.scene, f.triangle)].r;
      float* const pixel = dst + static_cast<size_t>(f.pixel) * channels;
      const float* const src = ts.source[j] == kOwnPixel ? pixel : behind + static_cast<size_t>(ts.source[j]) * channels;
      const Rgb& it = ts.colour[j];
      if (channels == 3) {
        for (int c = 0; c < 3; ++c) {
          const double ic = (F & kColour) != 0 ? it[c] : it.r;
          pixel[c] = store(r * ic + (1.0 - r) * src[c], tile_replaced);
        }
      } else {
        const double ic = (F & kColour) != 0 ? luminance(it) : it.r;
        pixel[0] = store(r * ic + (1.0 - r) * src[0], tile_replaced);
      }
    }
    replaced[t] = tile_replaced;
  });
  fragments += n;
  size_t total = 0;
  for (size_t r : replaced) total += r;
  return total;
}

using ShadeFn = ShadeCounts (*)(const ShadeJob&);
using BlendFn = size_t (*)(const BlendJob&, size_t&);

template <size_t... I>
constexpr std::array<ShadeFn, sizeof...(I)> shade_table(std::index_sequence<I...>) {
  return {&shade_frame<static_cast<uint32_t>(I)>...};
}
template <size_t... I>
constexpr std::array<BlendFn, sizeof...(I)> blend_table(std::index_sequence<I...>) {
  return {&blend_transparent<static_cast<uint32_t>(I)>...};
}
// One kernel per subset of the kernel bits: 64 variants, chosen per frame.
constexpr auto kShadeKernels = shade_table(std::make_index_sequence<kKernelBits + 1>{});
constexpr auto kBlendKernels = blend_table(std::make_index_sequence<kKernelBits + 1>{});

SpecularCurve as_table(const SpecularCurve& c) {
  if (c.kind != SpecularCurve::Kind::kConstant) return c;
  SpecularCurve t;
  t.kind = SpecularCurve::Kind::kTable;
  t.table = {{0.0, c.constant}, {90.0, c.constant}};
  return t;
}

}  // namespace

struct Renderer::Cache {
  bool geometry_built = false;
  Geometry geometry;
  std::vector<uint32_t> opaque, transparent;
  std::vector<std::vector<LightSample>> samples;                      // per light
  std::vector<std::unique_ptr<ShadowMap>> maps;                       // per light
  std::vector<std::vector<std::unique_ptr<ShadowPolyhedra>>> polys;   // per light, per sample
  std::vector<std::unique_ptr<ShadowPattern>> patterns;               // per light
  bool shadows_built = false;
  VisibilityBuffer visibility;  // kept between frames: no page faults for a new buffer each frame
  RasterScratch raster_scratch;  // likewise the rasterizer's working memory
  TransparentScratch transparent_pass;  // and the transparent pass's
  Texture white = checker_texture("identity-white", 1, 1, 1.0f, 1.0f);
  Texture flat = checker_texture("identity-flat", 1, 1, 0.0f, 0.0f);
};

Renderer::Renderer(Scene scene) : scene_(std::move(scene)), cache_(std::make_unique<Cache>()) { validate(scene_); }
Renderer::~Renderer() = default;

void Renderer::set_camera(const Camera& camera) {
  Scene probe = scene_;
  probe.camera = camera;
  validate_camera(probe.camera);
  scene_.camera = camera;
}

Frame<float> Renderer::render(int width, int height, const RenderOptions& options, RenderStats* stats_out) {
  Frame<float> frame;
  render_into(frame, width, height, options, stats_out);
  return frame;
}

void Renderer::render_into(Frame<float>& frame, int width, int height, const RenderOptions& options,
                           RenderStats* stats_out) {
  const int channels = options.colour ? 3 : 1;
  check_frame_size(width, height, channels, "render size");
  RenderStats stats;
  const int threads = options.threads > 0 ? options.threads
                                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const uint32_t features = scene_features(scene_);
  const uint32_t active = options.force_all_features ? kAllFeatures : features;
  stats.features = features;
  stats.kernel = active & kKernelBits;
  Cache& c = *cache_;
  auto stage = [&](const char* name, bool ran, double ms, std::string note) {
    stats.stages.push_back({name, ran, ms, std::move(note)});
  };

  // Geometry: once per Renderer.
  {
    const auto t = Clock::now();
    if (!c.geometry_built) {
      c.geometry = build_geometry(scene_);
      for (uint32_t i = 0; i < c.geometry.triangle_count(); ++i) {
        (c.geometry.objects[c.geometry.triangle_object[i]].transparent ? c.transparent : c.opaque).push_back(i);
      }
      c.geometry_built = true;
      stage("geometry", true, ms_since(t), std::to_string(c.geometry.triangle_count()) + " triangles");
    } else {
      stage("geometry", false, 0.0, "reused from an earlier frame");
    }
  }
  const Geometry& g = c.geometry;
  stats.triangles = g.triangle_count();

  // View-independent shadow data: once per Renderer, reused by every frame.
  {
    const bool any = (features & kShadows) != 0;
    double t_map = 0, t_poly = 0, t_pattern = 0;
    const bool first = !c.shadows_built;
    if (!c.shadows_built) {
      const size_t nl = scene_.lights.size();
      c.samples.resize(nl);
      c.maps.resize(nl);
      c.polys.resize(nl);
      c.patterns.resize(nl);
      for (size_t l = 0; l < nl; ++l) {
        const Light& light = scene_.lights[l];
        c.samples[l] = light_samples(light);
        if (light.shadow == ShadowKind::kMap) {
          const auto t = Clock::now();
          c.maps[l] = std::make_unique<ShadowMap>(g, c.opaque, c.samples[l][0], light.shadow_map_size,
                                                  light.shadow_bias, threads);
          t_map += ms_since(t);
        } else if (light.shadow == ShadowKind::kPolyhedra || light.shadow == ShadowKind::kPattern) {
          const auto t = Clock::now();
          for (const LightSample& s : c.samples[l]) c.polys[l].push_back(std::make_unique<ShadowPolyhedra>(g, c.opaque, s));
          t_poly += ms_since(t);
          if (light.shadow == ShadowKind::kPattern) {
            const auto tp = Clock::now();
            std::vector<const ShadowPolyhedra*> per_sample;
            for (const auto& p : c.polys[l]) per_sample.push_back(p.get());
            c.patterns[l] = std::make_unique<ShadowPattern>(scene_, g, per_sample, light.pattern_size, threads);
            t_pattern += ms_since(tp);
          }
        }
      }
      c.shadows_built = true;
    }
    auto shadow_stage = [&](const char* name, uint32_t bit, double ms, const char* what) {
      if (!(features & bit)) stage(name, false, 0.0, std::string("no light uses ") + what);
      else if (first) stage(name, true, ms, "built once; valid for every viewpoint");
      else stage(name, false, 0.0, "reused from an earlier frame (lights and objects unchanged)");
    };
    (void)any;
    shadow_stage("shadow_maps", kShadowMaps, t_map, "shadow maps");
    shadow_stage("shadow_polyhedra", kShadowPolyhedra | kShadowPatterns, t_poly, "shadow polyhedra");
    shadow_stage("shadow_patterns", kShadowPatterns, t_pattern, "shadow patterns");
  }

  // Prepare per-frame constants.
  Prepared sc;
  sc.geometry = &g;
  sc.ambient = scene_.ambient;
  sc.eye = scene_.camera.eye;
  const bool forced = options.force_all_features;
  for (const Material& m : scene_.materials) {
    PreparedMaterial p;
    p.kd = m.kd;
    p.curve = forced ? as_table(m.specular) : m.specular;
    p.exponent = m.exponent;
    p.has_specular = forced || m.specular.kind != SpecularCurve::Kind::kConstant || m.specular.constant != 0.0;
    auto bind = [&](const TextureRef& ref, const Texture*& tex, MappingBasis& basis, const Texture& identity) {
      if (ref.used()) {
        tex = &scene_.textures[ref.texture];
        basis = prepare_mapping(ref.mapping);
      } else if (forced) {
        tex = &identity;
        basis = prepare_mapping(Mapping{});
      }
    };
    bind(m.pattern, p.pattern, p.pattern_map, c.white);
    bind(m.reflectivity, p.reflectivity, p.reflectivity_map, c.white);
    if (m.bump_height != 0.0 || forced) bind(m.bump, p.bump, p.bump_map, c.flat);
    p.bump_height = m.bump_height;
    p.r = m.transparent ? m.r : 1.0;
    p.refraction_shift = m.transparent ? m.refraction_shift : 0.0;
    sc.materials.push_back(p);
  }
  for (size_t l = 0; l < scene_.lights.size(); ++l) {
    PreparedLight p;
    p.samples = &c.samples[l];
    p.map = c.maps[l].get();
    p.pattern = c.patterns[l].get();
    for (const auto& poly : c.polys[l]) p.polyhedra.push_back(poly.get());
    p.per_sample_test = scene_.lights[l].shadow == ShadowKind::kPolyhedra;
    sc.lights.push_back(std::move(p));
  }

  // Visibility. A frame of this size is reused as it is: shading writes every pixel.
  if (frame.width() != width || frame.height() != height || frame.channels() != channels) {
    frame = Frame<float>(width, height, channels, 0.0f);
  }
  VisibilityBuffer& vb = c.visibility;
  RasterJob job;
  job.geometry = &g;
  job.view_projection = view_projection(scene_.camera, width, height);
  job.projection = Projection::kPerspective;
  job.min_key = far_key(scene_.camera);
  job.cull_back_faces = true;
  job.threads = threads;
  job.scratch = &c.raster_scratch;
  {
    const auto t = Clock::now();
    vb.reset(width, height);
    job.triangles = &c.opaque;
    rasterize(job, vb);
    stage("raster", true, ms_since(t), "tiled z-buffer, " + std::to_string(threads) + " threads");
  }
  // Shading.
  {
    const auto t = Clock::now();
    ShadeJob sj{&sc, &vb, &frame, threads};
    const ShadeCounts counts = kShadeKernels[stats.kernel](sj);
    stats.replaced_nonfinite += counts.replaced;
    stats.shaded_pixels += counts.shaded;
    std::string note = "kernel:";
    for (const std::string& n : feature_names(stats.kernel)) note += " " + n;
    if (stats.kernel == 0) note += " ambient+diffuse only";
    stage("shade", true, ms_since(t), note);
  }
  // Transparency.
  if ((active & kTransparency) != 0) {
    const auto t = Clock::now();
    // Depth sort: farthest first by the sum of the squared distances of the triangle's
    // vertices from the eye, ties in list order. That is a total order, so each thread
    // sorts a run of the list and the runs are merged into the one result.
    TransparentScratch& ts = c.transparent_pass;
    const std::vector<uint32_t>& list = c.transparent;
    ts.order.resize(list.size());
    const int runs = static_cast<int>(std::min<size_t>(threads, list.size() / 2048 + 1));
    auto run_start = [&](int r) { return ts.order.begin() + static_cast<ptrdiff_t>(list.size() * r / runs); };
    auto farther = [](const std::pair<double, uint32_t>& a, const std::pair<double, uint32_t>& b) {
      return a.first > b.first || (a.first == b.first && a.second < b.second);
    };
    parallel_for(runs, threads, [&](int r) {
      for (auto o = run_start(r); o != run_start(r + 1); ++o) {
        const uint32_t k = static_cast<uint32_t>(o - ts.order.begin());
        const size_t tri = list[k];
        double d = 0;
        for (int v = 0; v < 3; ++v) {
          const glm::dvec3 q = g.positions[g.indices[3 * tri + v]] - scene_.camera.eye;
          d += glm::dot(q, q);
        }
        *o = {d, k};
      }
      std::sort(run_start(r), run_start(r + 1), farther);
    });
    for (int r = 1; r < runs; ++r) std::inplace_merge(ts.order.begin(), run_start(r), run_start(r + 1), farther);
    std::vector<uint32_t>& sorted = ts.sorted;
    sorted.resize(list.size());
    for (size_t i = 0; i < list.size(); ++i) sorted[i] = list[ts.order[i].second];
    RasterJob tj = job;
    tj.triangles = &sorted;
    tj.cull_back_faces = false;  // both walls of a glass solid transmit
    tj.reuse_vertices = true;     // the opaque pass transformed the same geometry for the same view
    const glm::dvec3 forward = glm::normalize(scene_.camera.target - scene_.camera.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, scene_.camera.up));
    const glm::dvec3 up = glm::cross(right, forward);
    BlendJob bj{&sc, &vb, &tj, &frame, right, up, &ts};
    stats.replaced_nonfinite += kBlendKernels[stats.kernel](bj, stats.transparent_fragments);
    stage("transparency", true, ms_since(t),
          std::to_string(sorted.size()) + " triangles depth-sorted, " +
              std::to_string(stats.transparent_fragments) + " fragments blended");
  } else {
    stage("transparency", false, 0.0, "no transparent material");
  }
  if (stats_out) *stats_out = std::move(stats);
}

Frame<float> render(const Scene& scene, int width, int height, const RenderOptions& options, RenderStats* stats) {
  Renderer r(scene);
  return r.render(width, height, options, stats);
}

Frame<float> render(const Scene& scene, int width, int height) { return render(scene, width, height, {}, nullptr); }

}  // namespace phosphor::shade
