"""Pillow's dithering, timed in memory (compute only): bilevel convert('1') (Floyd-Steinberg,
Pillow's default) and a 4-grey quantize with Floyd-Steinberg. Writes each output as PNG for
scoring and prints "name levels cpu_seconds path" per method (median CPU time of reps).
    python3 peer_pillow.py IN.pgm REPS OUT_DIR
"""
import sys
import time

from PIL import Image


def median_cpu(work, reps):
    times = []
    out = None
    for _ in range(reps):
        start = time.process_time()
        out = work()
        times.append(time.process_time() - start)
    times.sort()
    return times[len(times) // 2], out


def main():
    path, reps, out_dir = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    grey = Image.open(path)
    grey.load()
    # Pillow's quantize() of an "L" image to a palette gives garbage in 9.4, so the
    # 4-level run starts from RGB (converted once, outside the timing).
    rgb = grey.convert("RGB")
    palette = Image.new("P", (1, 1))
    palette.putpalette([0, 0, 0, 85, 85, 85, 170, 170, 170, 255, 255, 255])
    runs = [
        ("convert('1')-fs", 2, lambda: grey.convert("1")),
        ("quantize-fs", 4, lambda: rgb.quantize(palette=palette, dither=Image.Dither.FLOYDSTEINBERG)),
    ]
    for name, levels, work in runs:
        seconds, out = median_cpu(work, reps)
        target = f"{out_dir}/pillow-{levels}.png"
        out.convert("L").save(target)
        print(name, levels, f"{seconds:.6f}", target)


if __name__ == "__main__":
    main()
