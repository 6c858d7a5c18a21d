// Per-stage medians of warm frames (the Renderer's own stage timers) plus the process CPU
// time per frame summed over all threads (Google Benchmark's CPU column counts only the
// calling thread). For profiling and for before/after comparisons under load:
//   shade_stage_times SCENE [width height frames threads forced]
// SCENE: lit10k | lit100k | featureless | demo | full | s2 | s2none (bench_scenes.h). threads 0 = all; forced 1 = every stage.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "bench/shade/bench_scenes.h"
#include "driver/error.h"
#include "host/shade/renderer.h"

namespace {

double cpu_ms() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

// FNV-1a over the frame's bytes: equal digests across builds or revisions mean bit-identical output.
uint64_t digest(const phosphor::Frame<float>& f) {
  uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(f.samples().data());
  for (size_t i = 0; i < f.samples().size() * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace phosphor;
  if (argc < 2) {
    std::fprintf(stderr, "usage: shade_stage_times lit10k|lit100k|featureless|demo|full|s2|s2none [width height frames threads forced]\n");
    return 2;
  }
  const std::string name = argv[1];
  const int w = argc > 3 ? std::atoi(argv[2]) : 640, h = argc > 3 ? std::atoi(argv[3]) : 480;
  const int frames = argc > 4 ? std::max(1, std::atoi(argv[4])) : 9;
  shade::RenderOptions o;
  o.colour = true;
  o.threads = argc > 5 ? std::atoi(argv[5]) : 0;
  o.force_all_features = argc > 6 && std::atoi(argv[6]) != 0;
  try {
    shade::Scene scene;
    if (name == "lit10k") scene = bench::lit_sphere(10000);
    else if (name == "lit100k") scene = bench::lit_sphere(100000);
    else if (name == "featureless") scene = bench::featureless();
    else if (name == "demo") scene = shade::default_scene();
    else if (name == "full") scene = bench::full_features();
    else if (name == "s2") scene = bench::reference_s2();
    else if (name == "s2none") scene = bench::reference_s2_featureless();
    else {
      std::fprintf(stderr, "shade_stage_times: unknown scene '%s' (lit10k, lit100k, featureless, demo, full, s2, s2none)\n", name.c_str());
      return 2;
    }
    shade::Renderer r(scene);
    Frame<float> f;
    r.render_into(f, w, h, o);  // builds geometry and shadow data
    std::map<std::string, std::vector<double>> stage;
    std::vector<double> wall, cpu;
    uint64_t last_digest = 0;
    for (int i = 0; i < frames; ++i) {
      shade::RenderStats st;
      const double c0 = cpu_ms();
      const auto t0 = std::chrono::steady_clock::now();
      r.render_into(f, w, h, o, &st);
      wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      cpu.push_back(cpu_ms() - c0);
      if (i == frames - 1) last_digest = digest(f);
      for (const auto& s : st.stages) {
        if (s.ran) stage[s.name].push_back(s.milliseconds);
      }
    }
    std::printf("%s %dx%d, %d warm frames, threads %d%s: wall median %.2f ms (min %.2f), CPU (all threads) median %.2f ms\n",
                name.c_str(), w, h, frames, o.threads, o.force_all_features ? ", forced all features" : "", median(wall),
                *std::min_element(wall.begin(), wall.end()), median(cpu));
    for (const auto& [n, t] : stage) std::printf("  %-14s %8.2f ms\n", n.c_str(), median(t));
    std::printf("  frame digest   %016llx\n", static_cast<unsigned long long>(last_digest));
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
