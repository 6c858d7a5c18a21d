#!/usr/bin/env bash
# Regenerates the error-against-time figures of docs/accuracy.md (docs/accuracy/*.svg and
# *.csv) from a build (default ./build), and prints the Pareto fronts and the settings'
# rows as the Markdown list the page quotes. Every figure is `phosphor report`'s own
# output, unedited. Takes several minutes: every point runs --repeats times, and the full
# scene's 256-sample reference render alone takes about a minute.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build}"
repeats="${REPEATS:-3}"
phosphor="$build/tools/phosphor/phosphor"
out=docs/accuracy
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# name, then the report's arguments
runs=()
for p in ssd1306-128x64 epd4-800x480 crt32-640x480 rgb565-320x240; do
  runs+=("$p-scene|--display $p")                                 # the demo scene
  runs+=("$p-chart|docs/images/test-chart.png --display $p")      # the test chart
done
runs+=("ssd1306-128x64-full|docs/scenes/full.json --display ssd1306-128x64")

for run in "${runs[@]}"; do
  name="${run%%|*}"
  # shellcheck disable=SC2086  # the arguments are words
  "$phosphor" report ${run#*|} --repeats "$repeats" --quiet --out "$tmp/$name" >"$tmp/$name.txt"
  cp "$tmp/$name/report.svg" "$out/$name.svg"
  cp "$tmp/$name/report.csv" "$out/$name.csv"
  # The console table is fixed-width: label (28), figure (16), value, median ms, spread
  # ms, Mpx/s, front. One line per report: its front, fastest first; then the settings' rows.
  awk -v name="$name" '
    function trim(s) { gsub(/^ +| +$/, "", s); return s }
    NR == 1 || /^(skipped|wrote):/ { next }
    {
      label = trim(substr($0, 1, 28)); n = split(substr($0, 30), f, " +")
      value = f[2]; ms = f[3]; front = (n >= 6 && f[6] == "yes")
      if (label !~ /^render /) {
        if (front) { nf++; fms[nf] = ms + 0; ftext[nf] = sprintf("%s %.1f dB %.3g ms", label, value, ms) }
        if (label ~ /=/) knobs = knobs sprintf("  %s: %s %.2f, %.4g ms%s\n", label, f[1], value, ms, front ? " (front)" : "")
      } else {
        knobs = knobs sprintf("  %s: %s %.2f, %.4g ms%s\n", substr(label, 8), f[1], value, ms, front ? " (front)" : "")
      }
    }
    END {
      for (i = 2; i <= nf; i++)  # fastest first
        for (j = i; j > 1 && fms[j] < fms[j - 1]; j--) {
          t = fms[j]; fms[j] = fms[j - 1]; fms[j - 1] = t; t = ftext[j]; ftext[j] = ftext[j - 1]; ftext[j - 1] = t
        }
      fronts = ""
      for (i = 1; i <= nf; i++) fronts = fronts (i > 1 ? ", " : "") ftext[i]
      printf "- `%s`: %s\n%s", name, fronts, knobs
    }' "$tmp/$name.txt"
done
