// The usb transport end to end — GudTransport → real libusb → usbdevfs ioctls emulated by
// umockdev → simulated GUD display — for the three display shapes of issue 6, full frames
// and a small damage rectangle (a 32×16 cursor-sized change). Reported per push: wall time
// (frames/s) and process CPU time (host + emulated kernel + device, all in this process).
// The in-process bridge (no libusb, no umockdev) runs as the peer, so the ratio shows what
// the USB path costs. The HID transport's lines are in hid_umockdev_bench.cpp.
// Run: bench/usb/run.sh (needs umockdev's preload).
#include <benchmark/benchmark.h>

#include "driver/usb/gud_transport.h"
#include "driver/usb/libusb_link.h"
#include "sim/bridge/in_process_link.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/gud/gud_display.h"
#include "bench/usb/bench_frames.h"

namespace phosphor {
namespace {

enum class Path { kUmockdev, kInProcess };

void run(benchmark::State& state, Path path, bool small_damage) {
  const DisplaySpec spec = bench::shape(static_cast<int>(state.range(0)));
  sim::gud_sim::GudDisplayConfig c;
  c.spec = spec;
  auto device = std::make_shared<sim::gud_sim::GudUsbDevice>(c);
  std::unique_ptr<sim::bridge::UmockdevBridge> bridge;
  std::unique_ptr<sim::bridge::InProcessBus> bus;
  usb::GudTransportOptions o;
  o.display = spec;
  std::unique_ptr<usb::GudTransport> t;
  if (path == Path::kUmockdev) {
    bridge = std::make_unique<sim::bridge::UmockdevBridge>();
    bridge->plug(device);
    t = std::make_unique<usb::GudTransport>(usb::libusb_opener({gud::kDefaultIds[0]}), o);
  } else {
    bus = std::make_unique<sim::bridge::InProcessBus>(device);
    t = std::make_unique<usb::GudTransport>(bus->opener(), o);
  }
  if (Status s = t->connect(); !s.ok()) {
    state.SkipWithError(s.to_string().c_str());
    return;
  }
  const bench::FramePair frames = bench::frame_pair(spec, small_damage);
  if (!t->push(frames.a, frames.full).ok()) {
    state.SkipWithError("first push failed");
    return;
  }
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    const Status s = t->push(flip ? frames.b : frames.a, frames.damage);
    if (!s.ok()) {
      state.SkipWithError(s.to_string().c_str());
      break;
    }
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bulk_B/frame"] =
      benchmark::Counter(static_cast<double>(t->stats().flush.bulk_bytes) / static_cast<double>(state.iterations() + 1));
  state.SetLabel(spec.name + (t->format() == gud::kFormatR1 ? " R1" : " R8") + (small_damage ? " damage 32x16" : " full"));
}

void BM_Umockdev_Full(benchmark::State& s) { run(s, Path::kUmockdev, false); }
void BM_Umockdev_Damage(benchmark::State& s) { run(s, Path::kUmockdev, true); }
void BM_InProcess_Full(benchmark::State& s) { run(s, Path::kInProcess, false); }
void BM_InProcess_Damage(benchmark::State& s) { run(s, Path::kInProcess, true); }

// MeasureProcessCPUTime: CPU of every thread (libusb's event thread and umockdev's worker too).
BENCHMARK(BM_Umockdev_Full)->DenseRange(0, 2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Umockdev_Damage)->DenseRange(0, 2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InProcess_Full)->DenseRange(0, 2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InProcess_Damage)->DenseRange(0, 2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phosphor

BENCHMARK_MAIN();
