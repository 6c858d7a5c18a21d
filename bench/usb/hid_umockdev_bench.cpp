// The hid transport end to end — HidapiTransport → real hidapi-libusb and libusb →
// usbdevfs ioctls emulated by umockdev → simulated HID bitmapped display — for the same
// three displays and frame pairs as the GUD lines (bench_frames.h). Blit Reports carry
// 4096 bytes of Blit Data each (the simulated display's Max Blit Size), sent by hid_write
// on the interrupt OUT endpoint; hidapi's own reader thread polls the interrupt IN
// endpoint meanwhile, and its CPU is counted too (MeasureProcessCPUTime).
#include <benchmark/benchmark.h>
#include <hidapi/hidapi.h>

#include "bench/usb/bench_frames.h"
#include "driver/hid/hidapi_transport.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/hid/hid_usb_display.h"

namespace phosphor {
namespace {

constexpr uint32_t kBlitCapacity = 4096;

void run(benchmark::State& state, bool small_damage) {
  const DisplaySpec spec = bench::shape(static_cast<int>(state.range(0)));
  sim::HidDisplayConfig c;
  c.spec = spec;
  c.blit_capacity = kBlitCapacity;
  sim::bridge::UmockdevBridge bridge;
  bridge.plug(std::make_shared<sim::HidUsbDisplay>(c));
  std::unique_ptr<hid::HidapiTransport> t;
  try {
    t = hid::HidapiTransport::open("", hid::HidOptions{spec});
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    hid_exit();
    return;
  }
  const bench::FramePair frames = bench::frame_pair(spec, small_damage);
  if (!t->push(frames.a, frames.full).ok()) {
    state.SkipWithError("first push failed");
    t.reset();
    hid_exit();
    return;
  }
  const uint64_t bytes_before = t->stats().bytes, reports_before = t->stats().reports;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    const Status s = t->push(flip ? frames.b : frames.a, frames.damage);
    if (!s.ok()) {
      state.SkipWithError(s.to_string().c_str());
      break;
    }
  }
  const auto n = static_cast<double>(std::max<int64_t>(state.iterations(), 1));
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bulk_B/frame"] = benchmark::Counter(static_cast<double>(t->stats().bytes - bytes_before) / n);
  state.counters["reports/frame"] = benchmark::Counter(static_cast<double>(t->stats().reports - reports_before) / n);
  state.SetLabel(spec.name + " " + std::to_string(t->bits_per_pixel()) + " bpp" +
                 (small_damage ? " damage 32x16" : " full"));
  t.reset();
  hid_exit();  // hidapi keeps one libusb context per process; the next run has a new bus
}

void BM_Hid_Full(benchmark::State& s) { run(s, false); }
void BM_Hid_Damage(benchmark::State& s) { run(s, true); }

BENCHMARK(BM_Hid_Full)->DenseRange(0, 2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hid_Damage)->DenseRange(0, 2)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace phosphor
