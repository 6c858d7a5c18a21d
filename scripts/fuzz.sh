#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang and runs each for a bounded time or count.
#   scripts/fuzz.sh [--seconds N | --runs N] [--jobs J] [TARGET…]
#     --seconds N  stop each target after N seconds (default 20)
#     --runs N     stop each target after N inputs instead (e.g. --runs 1000000)
#     TARGET       scene_json, pfm, pnm, png, … (default: every fuzz/*_fuzzer.cpp)
# Seeds come from fuzz/corpus/TARGET (read only); the inputs a run discovers go to
# build-fuzz/corpus/TARGET, so they carry over between runs without touching the repo.
# A finding (crash, sanitizer report, timeout, out-of-memory) is saved under
# build-fuzz/findings/TARGET/, the script names it and exits non-zero. Known crash inputs in
# fuzz/regressions/TARGET/ are replayed first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

seconds=20
runs=""
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown flag $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if [ ${#targets[@]} -eq 0 ]; then
  for f in fuzz/*_fuzzer.cpp; do t="$(basename "$f" _fuzzer.cpp)"; targets+=("$t"); done
fi

cc="${PHOSPHOR_FUZZ_CC:-clang-14}"
cxx="${PHOSPHOR_FUZZ_CXX:-clang++-14}"
if ! command -v "$cxx" >/dev/null; then
  echo "fuzz.sh: $cxx not found; install the packages in scripts/packages/fuzz.txt (scripts/install-deps.sh)" >&2
  exit 1
fi
build=build-fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$cc" \
  -DCMAKE_CXX_COMPILER="$cxx" -DPHOSPHOR_BUILD_TESTS=OFF -DPHOSPHOR_BUILD_FUZZERS=ON >/dev/null
bins=()
for t in "${targets[@]}"; do
  [ -f "fuzz/${t}_fuzzer.cpp" ] || { echo "fuzz.sh: no target '$t' (no fuzz/${t}_fuzzer.cpp)" >&2; exit 2; }
  bins+=("${t}_fuzzer")
done
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target "${bins[@]}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
summary=()
for t in "${targets[@]}"; do
  bin="$build/fuzz/${t}_fuzzer"
  work="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  if [ -d "fuzz/regressions/$t" ] && [ -n "$(ls -A "fuzz/regressions/$t")" ]; then
    echo "== $t: replaying fuzz/regressions/$t"
    "$bin" fuzz/regressions/"$t"/* >/dev/null 2>&1 || { echo "fuzz.sh: $t: a regression input fails again" >&2; status=1; continue; }
  fi
  args=(-timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$findings/")
  [ -f "fuzz/$t.dict" ] && args+=(-dict="fuzz/$t.dict")
  if [ -n "$runs" ]; then args+=(-runs="$runs"); else args+=(-max_total_time="$seconds"); fi
  seeds=()
  [ -d "fuzz/corpus/$t" ] && seeds+=("fuzz/corpus/$t")
  echo "== $t: ${runs:+$runs inputs}${runs:-$seconds s}"
  log="$build/findings/$t.log"
  start=$(date +%s)
  if nice -n 10 "$bin" "${args[@]}" "$work" "${seeds[@]}" >"$log" 2>&1; then
    result="no finding"
  else
    result="FINDING: $(grep -m1 -E 'ERROR|runtime error|deadly signal|Test unit written' "$log" || tail -1 "$log")"
    status=1
    tail -40 "$log" >&2
  fi
  executed=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
  summary+=("$(printf '%-12s %12s inputs %6ss  %s' "$t" "${executed:-?}" "$(( $(date +%s) - start ))" "$result")")
done
echo "== fuzz summary"
printf '%s\n' "${summary[@]}"
exit $status
