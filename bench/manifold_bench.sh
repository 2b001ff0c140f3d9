#!/usr/bin/env bash
# Caustics "manifold" against "path" and "off" (issue 24, docs/rendering.md "Caustics"): the
# sun-lit shallow lake (the real patch of tests/cli/render_lib.bash stretched over 5 x 5 units,
# height scale 0.15, a sand bed 0.3 below the rest level, a sun of intensity 3 and 0.53 degrees,
# the default sky, a low camera, photoreal, max_depth 8) rendered SEEDS times with independent
# seeds at SPP in each mode, the modes interleaved. Prints per mode: the frame's render time
# (the summary line's seconds, mean over the seeds), the image mean, and the per-pixel
# variance over the seeds (of the luminance, unbiased, averaged over the pixels; also over the
# pixels that see the water, where "off" and "manifold" differ from the dry sand and sky);
# then the variance ratio path / manifold, the cost a sample of manifold relative to off, and
# the solver's figures (the per-frame line of `watercast render` in manifold mode). With CYCLES
# "cycles" (and blender installed), the manifold scene is also exported (`watercast export --to
# blender`, render.seed = each seed; caustics manifold exports as plain glass: Cycles path
# traces the caustics, its clamp off) and rendered by Cycles at the same spp and size in the
# same loop; its time is the blender command's wall time (Blender's start and the scene's load
# included).
# Usage: bench/manifold_bench.sh [WATERCAST] [SPP] [SEEDS] [WxH] [CYCLES]
#        (defaults: build/bin/watercast, 16, 4, 240x135, no)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
spp=${2:-16}
seeds=${3:-4}
res=${4:-240x135}
cycles=${5:-no}
modes="off path manifold"
if [ "$cycles" = cycles ]; then
  command -v blender >/dev/null || { echo "manifold_bench: no blender for the Cycles run" >&2; exit 1; }
  modes="$modes cycles"
fi
[ -x "$wc_bin" ] || { echo "manifold_bench: no program $wc_bin (build it first)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "manifold_bench: needs oiiotool" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
. bench/sun_lit_lake.bash
for mode in off path manifold; do sun_lit_lake "$T/s" "$mode"; done
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); $res, $spp spp, $seeds seeds"
for seed in $(seq 1 "$seeds"); do
  for mode in $modes; do
    if [ "$mode" = cycles ]; then
      python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); s["render"]["seed"] = int(sys.argv[3]); w, h = sys.argv[4].split("x"); s["render"]["resolution"] = [int(w), int(h)]; json.dump(s, open(sys.argv[2], "w"))' \
        "$T/s/manifold.json" "$T/s/cy$seed.json" "$seed" "$res"
      "$wc_bin" --quiet export "$T/s/cy$seed.json" --to blender -o "$T/cy$seed" --frames 2-2 >/dev/null
      start=$(date +%s.%N)
      blender -b --factory-startup --python "$T/cy$seed/load.py" -- --render-frame 2 --samples "$spp" \
        --output "$T/cycles.$seed.0002.exr" >"$T/cycles.$seed.log" 2>&1
      echo "cycles $(echo "$(date +%s.%N) - $start" | bc)" >>"$T/times"
      oiiotool --dumpdata "$T/cycles.$seed.0002.exr" >"$T/cycles.$seed.txt"
      continue
    fi
    "$wc_bin" render "$T/s/$mode.json" -o "$T/$mode.$seed.####.exr" --frames 2 --resolution "$res" \
      --spp "$spp" --seed "$seed" 2>/dev/null >"$T/$mode.$seed.log"
    awk -v m="$mode" '/^frame 2: [0-9.]+ s,/ {print m, $3}' "$T/$mode.$seed.log" >>"$T/times"
    grep "^frame 2: manifold" "$T/$mode.$seed.log" >>"$T/solver" || true
    oiiotool --dumpdata "$T/$mode.$seed.0002.exr" >"$T/$mode.$seed.txt"
  done
done
python3 - "$T" "$seeds" $modes <<'PY'
import sys
T, S, modes = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
sys.path.insert(0, "bench")
from dump_luminance import luminance as read_dump
img = {m: [read_dump(f"{T}/{m}.{s}.txt") for s in range(1, S + 1)] for m in modes}
times = {}
for line in open(f"{T}/times"):
    m, t = line.split()
    times.setdefault(m, []).append(float(t))
n = len(img["off"][0])
mean = {m: [sum(im[i] for im in v) / S for i in range(n)] for m, v in img.items()}
# The water: pixels where the "off" image is not the sky or the dry sand beside the footprint
# (those are the same in every mode: off and manifold differ there by under 1e-6).
water = [i for i in range(n) if abs(mean["manifold"][i] - mean["off"][i]) > 1e-6]
def var(m, idx):
    v = img[m]
    tot = 0.0
    for i in idx:
        mu = mean[m][i]
        tot += sum((im[i] - mu) ** 2 for im in v) / (S - 1)
    return tot / max(1, len(idx))
allpx = range(n)
res = {}
for m in modes:
    res[m] = (var(m, allpx), var(m, water))
    print(f"{m:9s} {sum(times[m]) / len(times[m]):6.2f} s a frame (runs {' '.join(f'{t:.2f}' for t in times[m])}), "
          f"image mean {sum(mean[m]) / n:.4f}, water mean {sum(mean[m][i] for i in water) / max(1, len(water)):.4f}, "
          f"per-pixel variance {res[m][0]:.4g} (water pixels, {len(water)} of {n}: {res[m][1]:.4g})")
print(f"variance path / manifold: {res['path'][0] / res['manifold'][0]:.1f}x (water pixels {res['path'][1] / res['manifold'][1]:.1f}x)")
if "cycles" in res:
    print(f"variance cycles / manifold: {res['cycles'][0] / res['manifold'][0]:.1f}x (water pixels {res['cycles'][1] / res['manifold'][1]:.1f}x)")
print(f"time a sample manifold / off: {sum(times['manifold']) / sum(times['off']):.2f}x; path / off: {sum(times['path']) / sum(times['off']):.2f}x")
PY
# The line: "frame 2: manifold N connections, S solutions each, I Newton steps a solve, R% of
# solves converged, B Bernoulli trials a connection (K cut); F% of first seeds converged".
awk '{c += $4; sol += $6 * $4; st += $9 * $4; cv += $14 * $4; tr += $18 * $4; cut += substr($23, 2); fs += $25 * $4}
  END {if (c > 0) printf "manifold solver: %.0f connections a frame, %.3f solutions each, %.2f Newton steps a solve, %.1f%% of solves converged, %.3f Bernoulli trials a connection, %d cut, %.1f%% of first seeds converged\n", c / NR, sol / c, st / c, cv / c, tr / c, cut, fs / c}' "$T/solver"
