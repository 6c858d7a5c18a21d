#!/usr/bin/env bash
# Builds and runs the usb-transport benchmark through umockdev (preloaded), with the
# in-process bridge as the peer in the same invocation; prints medians and the ratio.
#   bench/usb/run.sh [build-dir]     (default: build-bench)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
dir="${1:-$root/build-bench}"
cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHOSPHOR_BUILD_BENCH=ON -DPHOSPHOR_BUILD_TESTS=OFF >/dev/null
cmake --build "$dir" -j2 --target bench_gud_umockdev
json="$dir/bench_gud_umockdev.json"
"$dir/umockdev-run.sh" "$dir/bench/usb/bench_gud_umockdev" --benchmark_repetitions=5 \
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
shapes = {0: "128x64 R1", 1: "800x480 R1", 2: "1024x768 R8"}
print("| display | update | umockdev frames/s | umockdev CPU ms/frame | bulk B/frame | in-process frames/s | in-process CPU ms/frame | CPU ratio |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for kind in ("Full", "Damage"):
    for s, label in shapes.items():
        u, p = by.get(("Umockdev", kind, s)), by.get(("InProcess", kind, s))
        if not u or not p: continue
        print(f"| {label} | {'full frame' if kind == 'Full' else '32x16 damage'} | {u['frames/s']:.0f} | {u['cpu_time']:.3f} | "
              f"{u['bulk_B/frame']:.0f} | {p['frames/s']:.0f} | {p['cpu_time']:.3f} | {u['cpu_time'] / p['cpu_time']:.1f}x |")
PY
