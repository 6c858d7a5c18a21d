// Throughput of every quantizer method: compute only, one thread unless the name says
// otherwise, input already in linear light (a smooth image with fine detail), output
// level numbers. Items/s = pixels/s. Run: build-bench/bench/quantize/quantize_bench
#include <benchmark/benchmark.h>

#include "bench/quantize/bench_frame.h"
#include "host/quantize/blue_noise.h"
#include "host/quantize/error_diffusion.h"
#include "host/quantize/ordered_packed.h"
#include "host/quantize/quantizer.h"
#include "io/srgb.h"

namespace phosphor::quantize {
namespace {

const Frame<float>& frame_of(int size) {
  static const Frame<float> small = bench_frame(512), large = bench_frame(4096);
  return size == 512 ? small : large;
}

void run_method(benchmark::State& state, const Method* m, int size, int levels, int threads, int dbs_rounds) {
  const Frame<float>& full = frame_of(size);
  // Expanding cells read one scene pixel per n×n device pixels: give them the scene
  // that fills the same device area.
  const Frame<float> input = m->expand > 1 ? crop(full, size / m->expand, size / m->expand) : full;
  const LevelTable table = bench_levels(levels);
  Options o;
  o.threads = threads;
  o.dbs_rounds = dbs_rounds;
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
        benchmark::RegisterBenchmark(name.c_str(), run_method, &m, size, levels, 1, Options{}.dbs_rounds)
            ->Unit(benchmark::kMillisecond);
        // DBS at other round counts than the default: the cost of a round.
        if (m.family != "dbs") continue;
        for (int rounds : {0, 1, 3}) {
          benchmark::RegisterBenchmark((name + "/rounds:" + std::to_string(rounds)).c_str(), run_method, &m, size,
                                       levels, 1, rounds)
              ->Unit(benchmark::kMillisecond);
        }
      }
    }
  }
  // Two threads for every method that threads (wavefront error diffusion, the per-pixel
  // methods): wall time, since both threads work, with the CPU time of the whole process.
  for (const Method& m : methods()) {
    if (!m.threaded || m.family == "dbs") continue;
    for (int size : {512, 4096}) {
      for (int levels : {2, 4}) {
        const std::string name =
            "quantize/" + m.name + "/" + std::to_string(size) + "/L" + std::to_string(levels) + "/threads:2";
        benchmark::RegisterBenchmark(name.c_str(), run_method, &m, size, levels, 2, Options{}.dbs_rounds)
            ->Unit(benchmark::kMillisecond)
            ->MeasureProcessCPUTime()
            ->UseRealTime();
      }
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
