// Throughput of every quantizer method: compute only, one thread unless the name says
// otherwise, input already in linear light (a smooth image with fine detail), output
// level numbers. Items/s = pixels/s. Run: build-bench/bench/quantize/quantize_bench
#include <benchmark/benchmark.h>

#include <cmath>

#include "host/quantize/blue_noise.h"
#include "host/quantize/error_diffusion.h"
#include "host/quantize/ordered_packed.h"
#include "host/quantize/quantizer.h"
#include "io/srgb.h"

namespace phosphor::quantize {
namespace {

Frame<float> test_frame(int size) {
  Frame<float> f(size, size, 1);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double u = static_cast<double>(x) / size, v = static_cast<double>(y) / size;
      const double smooth = 0.5 + 0.4 * std::sin(6.0 * u + 2.0 * v) * std::cos(5.0 * v);
      const double detail = 0.08 * std::sin(x * 0.9) * std::sin(y * 1.3);
      f.at(x, y) = static_cast<float>(std::clamp(smooth + detail, 0.0, 1.0));
    }
  }
  return f;
}

const Frame<float>& frame_of(int size) {
  static const Frame<float> small = test_frame(512), large = test_frame(4096);
  return size == 512 ? small : large;
}

// What the devices have: bilevel, and four levels spaced evenly in sRGB codes
// (linear 0, 0.091, 0.402, 1), the reference's level sets.
LevelTable table_of(int levels) {
  if (levels == 2) return LevelTable::linear(2);
  return LevelTable::from_table({0.0, srgb_to_linear(85 / 255.0), srgb_to_linear(170 / 255.0), 1.0});
}

void run_method(benchmark::State& state, const Method* m, int size, int levels, int threads) {
  const Frame<float>& full = frame_of(size);
  // Expanding cells read one scene pixel per n×n device pixels: give them the scene
  // that fills the same device area.
  const Frame<float> input = m->expand > 1 ? crop(full, size / m->expand, size / m->expand) : full;
  const LevelTable table = table_of(levels);
  Options o;
  o.threads = threads;
  for (auto _ : state) {
    LevelFrame out = m->run(input, table, o);
    benchmark::DoNotOptimize(out.samples().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(size) * size);
}

void packed_ordered(benchmark::State& state, int size, bool blue) {
  std::array<float, 256> decode{};
  for (int c = 0; c < 256; ++c) decode[c] = static_cast<float>(srgb_to_linear(c / 255.0));
  Frame<uint8_t> codes(size, size, 1);
  const Frame<float>& f = frame_of(size);
  for (size_t i = 0; i < codes.samples().size(); ++i) codes.samples()[i] = linear_to_srgb8(f.samples()[i]);
  const PackedOrderedDither dither(blue ? blue_noise_64() : bayer_matrix(8), LevelTable::linear(2), decode);
  const size_t pitch = (size + 7) / 8;
  std::vector<uint8_t> out(pitch * size);
  for (auto _ : state) {
    dither.run(codes, out.data(), pitch);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(size) * size);
  state.SetLabel(PackedOrderedDither::instruction_set());
}

int register_all() {
  for (const Method& m : methods()) {
    for (int size : {512, 4096}) {
      // DBS is the quality reference, not a real-time method: about 1 Mpx/s, so 4096²
      // (16.8 Mpx, tens of seconds per run) is left out; its speed goal is at 512².
      if (m.family == "dbs" && size > 512) continue;
      for (int levels : {2, 4}) {
        const std::string name = "quantize/" + m.name + "/" + std::to_string(size) + "/L" + std::to_string(levels);
        benchmark::RegisterBenchmark(name.c_str(), run_method, &m, size, levels, 1)->Unit(benchmark::kMillisecond);
      }
    }
  }
  for (const char* name : {"fs", "jjn"}) {
    for (int threads : {2}) {
      const std::string n = std::string("quantize/") + name + "/4096/L2/threads:" + std::to_string(threads);
      benchmark::RegisterBenchmark(n.c_str(), run_method, &find_method(name), 4096, 2, threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  for (int size : {512, 4096}) {
    benchmark::RegisterBenchmark(("packed/bayer8/" + std::to_string(size)).c_str(), packed_ordered, size, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("packed/bluenoise/" + std::to_string(size)).c_str(), packed_ordered, size, true)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}

}  // namespace
}  // namespace phosphor::quantize

int main(int argc, char** argv) {
  phosphor::quantize::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
