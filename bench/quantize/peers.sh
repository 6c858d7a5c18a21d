#!/usr/bin/env bash
# Quantizer peers: ImageMagick 6, netpbm and Pillow run on the same input as phosphor (the
# bench frame of bench/quantize/bench_frame.h, sRGB-encoded 8-bit grey) at the same sizes,
# in one invocation, and one table with the ratios.
#   bash bench/quantize/peers.sh [build-dir]        SIZES="512 4096" REPS=5 SCORE_MAX=1024
# Mpx/s is from median CPU time, one thread everywhere (ImageMagick with -limit thread 1):
# the command-line tools minus the median of the same tool reading and writing the same
# image (decode + encode, what they must do besides dithering); Pillow and phosphor compute
# only, in memory. HVS-PSNR (Näsänen, S = 3000) in linear light: every output is read as
# the sRGB codes it holds, decoded at the edge, against the decoded input; it is computed
# for sizes up to SCORE_MAX. The peers' packages are in bench/quantize/packages.txt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build-bench}"
sizes="${SIZES:-512 4096}"
reps="${REPS:-5}"
score_max="${SCORE_MAX:-1024}"

bash "$root/scripts/install-deps.sh" "$root/bench/quantize/packages.txt"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPHOSPHOR_BUILD_TESTS=OFF -DPHOSPHOR_BUILD_BENCH=ON >/dev/null
cmake --build "$build" -j2 --target quantize_peer >/dev/null
qp="$build/bench/quantize/quantize_peer"
# Debian's own binaries by their package names, so that nothing else called "convert"
# or "python3" on PATH stands in for them.
im=convert-im6.q16
python=/usr/bin/python3
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$qp" palette 2 "$work/bw.pgm"
"$qp" palette 4 "$work/grey4.pgm"

# The peers: tool | method | levels | phosphor method compared | I/O baseline | command.
# IN and OUT are replaced by the input PGM and the output file.
peers=(
  "ImageMagick|FS -remap (sRGB codes)|2|fs|im|$im IN -limit thread 1 -dither FloydSteinberg -remap $work/bw.pgm OUT.pgm"
  "ImageMagick|FS -colorspace RGB (linear)|2|fs|im|$im IN -limit thread 1 -colorspace RGB -dither FloydSteinberg -remap $work/bw.pgm -colorspace sRGB OUT.pgm"
  "ImageMagick|-ordered-dither o8x8|2|bayer8|im|$im IN -limit thread 1 -ordered-dither o8x8 OUT.pgm"
  "ImageMagick|FS -remap 4 greys|4|fs|im|$im IN -limit thread 1 -dither FloydSteinberg -remap $work/grey4.pgm OUT.pgm"
  "ImageMagick|-ordered-dither o8x8,4|4|bayer8|im|$im IN -limit thread 1 -ordered-dither o8x8,4 OUT.pgm"
  "netpbm|pamditherbw -fs (serpentine)|2|fs-serpentine|np|pamditherbw -fs IN > OUT.pam"
  "netpbm|pamditherbw -dither8 (Bayer 16)|2|bayer16|np|pamditherbw -dither8 IN > OUT.pam"
  "netpbm|pnmremap -fs 4 greys|4|fs|np|pnmremap -fs -mapfile=$work/grey4.pgm IN > OUT.pgm 2>/dev/null"
)
declare -A baseline_cmd=(
  [im]="$im IN -limit thread 1 OUT.pgm"
  [np]="pamtopnm IN > OUT.pgm"
)
phosphor_methods=("fs 2" "fs-serpentine 2" "bayer8 2" "bayer16 2" "packed-bayer8 2" "fs 4" "bayer8 4")

mpx() { awk -v px="$1" -v s="$2" 'BEGIN { if (s > 0) printf "%.1f", px / s / 1e6; else printf "n/a" }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a != "n/a" && b != "n/a" && b > 0) printf "%.1f", a / b; else printf "n/a" }'; }
delta() { awk -v a="$1" -v b="$2" 'BEGIN { if (a != "—" && b != "—") printf "%+.2f", a - b; else printf "—" }'; }
# Runs a command line with IN/OUT substituted, through sh (for the redirections).
cmdline() { local c="${1//IN/$2}"; echo "${c//OUT/$3}"; }

echo "# quantizer peers: $(nproc) CPUs, load $(cut -d' ' -f1-3 /proc/loadavg), $reps runs each (medians)"
echo "# $(convert-im6.q16 -version | head -1 | cut -d' ' -f2-3), netpbm $(dpkg-query -W -f='${Version}' netpbm), Pillow $($python -c 'import PIL; print(PIL.__version__)')"
echo
printf '| tool | method | levels | size | Mpx/s | HVS-PSNR dB | vs phosphor | phosphor Mpx/s | phosphor dB | speed ×phosphor/peer | Δ dB |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
for size in $sizes; do
  in="$work/in$size.pgm"
  "$qp" frame "$size" "$in"
  px=$((size * size))
  score=1; [ "$size" -le "$score_max" ] || score=0
  declare -A p_mpx=() p_db=()
  for entry in "${phosphor_methods[@]}"; do
    read -r method levels <<<"$entry"
    if [ $score = 1 ]; then
      read -r cpu db _ < <("$qp" phosphor "$method" "$levels" "$in" "$reps")
    else
      read -r cpu < <("$qp" phosphor "$method" "$levels" "$in" "$reps" --no-score); db="—"
    fi
    p_mpx[$method/$levels]=$(mpx $px "$cpu"); p_db[$method/$levels]=$db
    printf '| phosphor | %s | %s | %s² | %s | %s | | | | | |\n' "$method" "$levels" "$size" "${p_mpx[$method/$levels]}" "$db"
  done
  declare -A base=()
  for kind in "${!baseline_cmd[@]}"; do
    read -r base[$kind] _ < <("$qp" time "$reps" sh -c "$(cmdline "${baseline_cmd[$kind]}" "$in" "$work/base")")
  done
  for entry in "${peers[@]}"; do
    IFS='|' read -r tool method levels versus kind cmd <<<"$entry"
    out="$work/peer"
    read -r cpu _ < <("$qp" time "$reps" sh -c "$(cmdline "$cmd" "$in" "$out")")
    speed=$(mpx $px "$(awk -v a="$cpu" -v b="${base[$kind]}" 'BEGIN { print a - b }')")
    db="—"
    if [ $score = 1 ]; then
      produced=$(ls "$out".* | head -1)
      if [ "${produced##*.}" = pam ]; then pnmtopng "$produced" > "$out.png"; produced="$out.png"; fi
      read -r db _ < <("$qp" score "$levels" "$in" "$produced")
    fi
    rm -f "$out".*
    pm=${p_mpx[$versus/$levels]}; pd=${p_db[$versus/$levels]}
    printf '| %s | %s | %s | %s² | %s | %s | %s | %s | %s | %s | %s |\n' "$tool" "$method" "$levels" "$size" "$speed" "$db" \
      "$versus" "$pm" "$pd" "$(ratio "$pm" "$speed")" "$(delta "$pd" "$db")"
  done
  while read -r name levels cpu produced; do
    speed=$(mpx $px "$cpu")
    db="—"; [ $score = 0 ] || read -r db _ < <("$qp" score "$levels" "$in" "$produced")
    pm=${p_mpx[fs/$levels]}; pd=${p_db[fs/$levels]}
    printf '| Pillow | %s | %s | %s² | %s | %s | fs | %s | %s | %s | %s |\n' "$name" "$levels" "$size" "$speed" "$db" \
      "$pm" "$pd" "$(ratio "$pm" "$speed")" "$(delta "$pd" "$db")"
  done < <($python "$root/bench/quantize/peer_pillow.py" "$in" "$reps" "$work")
done
