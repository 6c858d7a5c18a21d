#!/usr/bin/env bash
# Regenerates the pictures in docs/display-model.md and docs/device-testing.md from a
# build (default ./build). Every picture is phosphor's own output, unedited.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build}"
phosphor="$build/tools/phosphor/phosphor"
img=docs/images
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# The demo on four presets (docs/display-model.md, "The presets side by side").
"$phosphor" demo --display ssd1306-128x64 --scale 3 --gap 1 --out "$tmp/ssd1306" >/dev/null
"$phosphor" demo --display sharp-400x240 --out "$tmp/sharp" >/dev/null
"$phosphor" demo --display epd4-800x480 --out "$tmp/epd4" >/dev/null
"$phosphor" demo --display crt32-640x480 --out "$tmp/crt32" >/dev/null
cp "$tmp/ssd1306/screen.png" "$img/preset-ssd1306-128x64.png"
cp "$tmp/sharp/screen.png" "$img/preset-sharp-400x240.png"
cp "$tmp/epd4/screen.png" "$img/preset-epd4-800x480.png"
cp "$tmp/crt32/screen.png" "$img/preset-crt32-640x480.png"
# A colour preset: the full-features scene, each component error-diffused on its own levels.
"$phosphor" render docs/scenes/full.json --display rgb565-320x240 --method fs --out "$tmp/rgb565" >/dev/null
cp "$tmp/rgb565/screen.png" "$img/preset-rgb565-320x240.png"

# Square pixels with a gap against the Gaussian beam spot (sigma 0.45 pitch).
"$phosphor" demo --display docs/displays/crt32-small.json --scale 6 --gap 1 --out "$tmp/square" >/dev/null
"$phosphor" demo --display docs/displays/crt32-small.json --scale 6 --physics --out "$tmp/spot" >/dev/null
cp "$tmp/square/screen.png" "$img/crt32-square-pixels.png"
cp "$tmp/spot/screen.png" "$img/crt32-beam-spot.png"

# A bright bar moving right: phosphor afterglow (crt32, tau 20 ms at 60 Hz) and e-paper
# ghosts (8 % per refresh). The bar images are written as PGM by this script.
frames=()
for i in 0 1 2 3; do
  f="$tmp/bar$i.pgm"
  {
    printf 'P5\n100 75\n255\n'
    for y in $(seq 0 74); do
      row=""
      for x in $(seq 0 99); do
        if [ "$y" -ge 25 ] && [ "$y" -lt 50 ] && [ "$x" -ge $((10 + 22 * i)) ] && [ "$x" -lt $((22 + 22 * i)) ]; then
          row+='\xff'
        else
          row+='\x00'
        fi
      done
      printf "$row"
    done
  } >"$f"
  frames+=("$f")
done
"$phosphor" play "${frames[@]}" --display docs/displays/crt32-small.json --physics --scale 4 --out "$tmp/glow" >/dev/null
"$phosphor" play "${frames[@]}" --display docs/displays/epd4-small.json --physics --scale 4 --out "$tmp/ghost" >/dev/null
cp "$tmp/glow/screen-0004.png" "$img/crt32-afterglow-frame4.png"
cp "$tmp/ghost/screen-0004.png" "$img/epd4-ghosts-frame4.png"

# A planted one-pixel fault caught by the device-level example test.
mkdir -p "$tmp/src/tests/testing/golden"
python3 - "$tmp/src/tests/testing/golden/ssd1306_ramp.pgm" <<'PY'
import sys
data = bytearray(open("tests/testing/golden/ssd1306_ramp.pgm", "rb").read())
header = len(b"P5\n128 64\n1\n")
data[header + 9 * 128 + 17] ^= 1   # pixel (17, 9)
open(sys.argv[1], "wb").write(data)
PY
PHOSPHOR_SOURCE_DIR="$tmp/src" PHOSPHOR_TEST_OUTPUT_DIR="$tmp/fail" \
  "$build/tests/testing/testing_test" --gtest_filter='DeviceExample.Ramp*' >"$tmp/fail.txt" 2>&1 || true
sed -n '/Failure/,/wrote/p' "$tmp/fail.txt" | sed -e 's/Actual: {.*}, /Actual: { 1024 framebuffer bytes }, /' -e "s|$tmp|/tmp/x|g" >"$img/device-test-failure.txt" || true
cp "$tmp/fail/ssd1306_ramp.expected.png" "$img/device-test-expected.png"
cp "$tmp/fail/ssd1306_ramp.actual.png" "$img/device-test-actual.png"
cp "$tmp/fail/ssd1306_ramp.diff.png" "$img/device-test-diff.png"
echo "make-display-docs: pictures written to $img"
