// Google Benchmark of the shading core: whole frames (raster + shading + passes) of the
// reference scenes, and the featureless scene through its own kernel versus forced
// through every stage. Quote medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "bench/shade/bench_scenes.h"
#include "host/shade/renderer.h"

namespace phosphor::bench {
namespace {

void frames(benchmark::State& state, const shade::Scene& scene, bool forced, bool cold, int threads = 0) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  shade::RenderOptions o;
  o.force_all_features = forced;
  o.threads = threads;
  shade::Renderer warm(scene);
  Frame<float> frame;
  warm.render_into(frame, w, h, o);  // geometry and shadow data are built once per Renderer
  for (auto _ : state) {
    if (cold) {
      shade::Renderer r(scene);
      benchmark::DoNotOptimize(r.render(w, h, o));
    } else {
      warm.render_into(frame, w, h, o);  // the frame is reused, as by a caller drawing an animation
      benchmark::DoNotOptimize(frame.samples().data());
    }
  }
  state.counters["Mpix/s"] = benchmark::Counter(static_cast<double>(w) * h, benchmark::Counter::kIsIterationInvariantRate);
}

// Args: width, height, triangles, threads (0 = all).
void BM_LitSphere(benchmark::State& s) {
  frames(s, lit_sphere(static_cast<int>(s.range(2))), false, false, static_cast<int>(s.range(3)));
}
void BM_Featureless(benchmark::State& s) { frames(s, featureless(), false, false); }
void BM_FeaturelessForcedAllFeatures(benchmark::State& s) { frames(s, featureless(), true, false); }
void BM_FullFeatures(benchmark::State& s) { frames(s, full_features(), false, false); }
void BM_FullFeaturesColdIncludingShadowBuild(benchmark::State& s) { frames(s, full_features(), false, true); }
// The reference's S2 (glbench2 "TBSAF, 4 lights") and its "none, 1 light" pair.
void BM_ReferenceS2(benchmark::State& s) { frames(s, reference_s2(), false, false); }
void BM_ReferenceS2Featureless(benchmark::State& s) { frames(s, reference_s2_featureless(), false, false); }

BENCHMARK(BM_LitSphere)
    ->Args({640, 480, 10000, 0})
    ->Args({640, 480, 100000, 0})
    ->Args({640, 480, 100000, 1})
    ->Args({1920, 1080, 100000, 0})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Featureless)->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FeaturelessForcedAllFeatures)->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullFeatures)->Args({640, 480})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReferenceS2)->Args({640, 480})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReferenceS2Featureless)->Args({640, 480})->Args({1920, 1080})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullFeaturesColdIncludingShadowBuild)->Args({640, 480})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace phosphor::bench

BENCHMARK_MAIN();
