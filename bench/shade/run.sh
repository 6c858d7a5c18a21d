#!/usr/bin/env bash
# Shading benchmarks: Google Benchmark medians of phosphor's renderer, then phosphor and
# Mesa llvmpipe on the same scenes in one process (quality gate, then interleaved timing),
# from the lit sphere (S1) to the reference's full ch.14 frame S2 (docs/scene-format.md).
#   bash bench/shade/run.sh [build-dir]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build-bench}"

bash "$root/scripts/install-deps.sh" "$root/bench/shade/packages.txt"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHOSPHOR_BUILD_TESTS=OFF -DPHOSPHOR_BUILD_BENCH=ON >/dev/null
cmake --build "$build" -j2 --target shade_bench shade_llvmpipe_peer
"$build/bench/shade/shade_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_filter='median|.' 2>&1 | grep -E 'Benchmark|median|---'
EGL_PLATFORM=surfaceless "$build/bench/shade/shade_llvmpipe_peer" "${RUNS:-7}"
