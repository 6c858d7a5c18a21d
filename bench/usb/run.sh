#!/usr/bin/env bash
# Builds and runs the USB transport benchmarks (GUD over libusb, HID over hidapi-libusb)
# through umockdev (preloaded), with the in-process GUD bridge as the peer in the same
# invocation; prints medians and the ratio.
#   bench/usb/run.sh [build-dir]     (default: build-bench)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dir="${1:-$root/build-bench}"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHOSPHOR_BUILD_BENCH=ON -DPHOSPHOR_BUILD_TESTS=OFF >/dev/null
cmake --build "$dir" -j2 --target bench_usb_umockdev
json="$dir/bench_usb_umockdev.json"
"$dir/umockdev-run.sh" "$dir/bench/usb/bench_usb_umockdev" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_min_time=0.3 --benchmark_out="$json" \
  --benchmark_out_format=json >/dev/null
python3 - "$json" <<'PY'
import json, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"]
by = {}
for b in runs:
    name = b["run_name"]                       # BM_Umockdev_Full/0
    path, kind = name.split("/")[0].split("_")[1:3]
    shape = int(name.split("/")[1])
    by[(path, kind, shape)] = b
shapes = {0: "128x64 1 bpp", 1: "800x480 1 bpp", 2: "1024x768 8 bpp"}
print("| display | update | GUD umockdev frames/s | GUD CPU ms/frame | GUD bulk B/frame | HID umockdev frames/s "
      "| HID CPU ms/frame | HID report B/frame | GUD in-process frames/s | GUD in-process CPU ms/frame | GUD CPU ratio |")
print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
def cell(b, key, fmt):
    return format(b[key], fmt) if b else "-"
for kind in ("Full", "Damage"):
    for s, label in shapes.items():
        u, h, p = by.get(("Umockdev", kind, s)), by.get(("Hid", kind, s)), by.get(("InProcess", kind, s))
        ratio = f"{u['cpu_time'] / p['cpu_time']:.1f}x" if u and p else "-"
        print(f"| {label} | {'full frame' if kind == 'Full' else '32x16 damage'} | {cell(u, 'frames/s', '.0f')} | "
              f"{cell(u, 'cpu_time', '.3f')} | {cell(u, 'bulk_B/frame', '.0f')} | {cell(h, 'frames/s', '.0f')} | "
              f"{cell(h, 'cpu_time', '.3f')} | {cell(h, 'bulk_B/frame', '.0f')} | {cell(p, 'frames/s', '.0f')} | "
              f"{cell(p, 'cpu_time', '.3f')} | {ratio} |")
PY
