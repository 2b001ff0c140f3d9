#!/usr/bin/env bash
# Caustics "manifold" reflection connections against "path" and "off" (issue 24 item 1, docs/
# rendering.md "Caustics"): the sun-lit shallow lake of bench/manifold_bench.sh (the real patch
# of tests/cli/render_lib.bash stretched over 5 x 5 units, height scale 0.15, a sand bed 0.3
# below, a sun of intensity 3 and 0.53 degrees, the default sky, max_depth 8) with a wall
# beside it: a free-standing pillar of radius 6 (light stone, 1.2 high), its face along the
# lake's edge x = 2.5; the sun 65 degrees from the zenith shines over the lake towards it; the
# camera over the lake looks at the wall, the water below it in view. Rendered SEEDS times with
# independent seeds at SPP in each mode, the modes interleaved. Prints per mode: the frame's
# render time (mean over the seeds), the mean and the per-pixel variance over the seeds of the
# luminance on the wall's pixels (those whose normal AOV faces -x, the lake) and over every
# pixel; the variance ratio path / manifold on the wall; the cost a sample of manifold and path
# relative to off; and the solver's figures for the refraction and the reflection connections
# (the per-frame lines of `watercast render` in manifold mode).
# Usage: bench/manifold_reflection_bench.sh [WATERCAST] [SPP] [SEEDS] [WxH]
#        (defaults: build/bin/watercast, 16, 4, 240x135)
# STILL=DIR: instead, frame 2 of the scene at SPP and WxH in "manifold" and in "path" (exposure
# -1.3) into DIR/reflection_manifold.png and DIR/reflection_path.png (docs/rendering.md).
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
spp=${2:-16}
seeds=${3:-4}
res=${4:-240x135}
modes="off path manifold"
[ -x "$wc_bin" ] || { echo "manifold_reflection_bench: no program $wc_bin (build it first)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "manifold_reflection_bench: needs oiiotool" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
render_scene "$T/s" >/dev/null
for mode in $modes; do
  python3 - "$T/s/scene.json" "$T/s/$mode.json" "$mode" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s.pop("objects", None)
s["surface"]["base"] = {"type": "rectangle", "size": [5, 5]}
s["set"] = [{"type": "pillar", "position": [8.5, 0], "radius": 6, "top": 1.2, "bottom": -1,
             "segments": 512, "color": [0.7, 0.68, 0.64], "color2": [0.7, 0.68, 0.64]}]
s["camera"] = {"position": [-0.6, -1.2, 0.9], "look_at": [2.5, 0.2, 0.35], "fov": 45}
s["lights"] = [{"type": "sun", "direction": [0.8966, 0.1, -0.4314], "intensity": 3, "angle": 0.53}]
s["environment"] = {"ground_depth": 0.3, "ground_color": [0.76, 0.66, 0.48]}
s["render"] = {"max_depth": 8, "caustics": sys.argv[3]}
json.dump(s, open(sys.argv[2], "w"))
PY
done
if [ -n "${STILL:-}" ]; then
  mkdir -p "$STILL"
  for mode in manifold path; do
    python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); s["render"]["exposure"] = -1.3; json.dump(s, open(sys.argv[1], "w"))' "$T/s/$mode.json"
    "$wc_bin" render "$T/s/$mode.json" -o "$T/still_$mode.####.png" --frames 2 --resolution "$res" --spp "$spp"
    cp "$T/still_$mode.0002.png" "$STILL/caustics_reflection_$mode.png"
  done
  exit 0
fi
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); $res, $spp spp, $seeds seeds"
for seed in $(seq 1 "$seeds"); do
  for mode in $modes; do
    "$wc_bin" render "$T/s/$mode.json" -o "$T/$mode.$seed.####.exr" --frames 2 --resolution "$res" \
      --spp "$spp" --seed "$seed" 2>/dev/null >"$T/$mode.$seed.log"
    awk -v m="$mode" '/^frame 2: [0-9.]+ s,/ {print m, $3}' "$T/$mode.$seed.log" >>"$T/times"
    grep "^frame 2: manifold [0-9]" "$T/$mode.$seed.log" >>"$T/solver" || true
    grep "^frame 2: manifold reflection" "$T/$mode.$seed.log" >>"$T/solver_r" || true
    oiiotool --dumpdata "$T/$mode.$seed.0002.exr" >"$T/$mode.$seed.txt"
  done
done
python3 - "$T" "$seeds" $modes <<'PY'
import sys
T, S, modes = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def read_dump(path):  # "Pixel (x, y): R G B A Z foam N.X N.Y N.Z ..."
    lum, nx = [], []
    for line in open(path):
        if "Pixel (" in line:
            v = line.split(":", 1)[1].split()
            lum.append(0.2126 * float(v[0]) + 0.7152 * float(v[1]) + 0.0722 * float(v[2]))
            nx.append(float(v[6]))
    return lum, nx
data = {m: [read_dump(f"{T}/{m}.{s}.txt") for s in range(1, S + 1)] for m in modes}
img = {m: [d[0] for d in v] for m, v in data.items()}
n = len(img["off"][0])
wall = [i for i in range(n) if data["off"][0][1][i] < -0.9]
times = {}
for line in open(f"{T}/times"):
    m, t = line.split()
    times.setdefault(m, []).append(float(t))
mean = {m: [sum(im[i] for im in v) / S for i in range(n)] for m, v in img.items()}
def var(m, idx):
    tot = 0.0
    for i in idx:
        mu = mean[m][i]
        tot += sum((im[i] - mu) ** 2 for im in img[m]) / (S - 1)
    return tot / max(1, len(idx))
res = {}
for m in modes:
    res[m] = (var(m, wall), var(m, range(n)))
    wm = sum(mean[m][i] for i in wall) / max(1, len(wall))
    print(f"{m:9s} {sum(times[m]) / len(times[m]):6.2f} s a frame (runs {' '.join(f'{t:.2f}' for t in times[m])}), "
          f"wall mean {wm:.4f} (pixels {len(wall)} of {n}), wall per-pixel variance {res[m][0]:.4g}, "
          f"image mean {sum(mean[m]) / n:.4f}, per-pixel variance {res[m][1]:.4g}")
print(f"wall variance path / manifold: {res['path'][0] / res['manifold'][0]:.1f}x (every pixel {res['path'][1] / res['manifold'][1]:.1f}x)")
print(f"time a sample manifold / off: {sum(times['manifold']) / sum(times['off']):.2f}x; path / off: {sum(times['path']) / sum(times['off']):.2f}x")
PY
# The lines: "frame 2: manifold[ reflection] N connections, S solutions each, I Newton steps a
# solve, R% of solves converged, B Bernoulli trials a connection (K cut); F% of first seeds
# converged" (the reflection line has one field more before the numbers).
for f in solver solver_r; do
  [ -s "$T/$f" ] || continue
  o=0
  [ "$f" = solver_r ] && o=1
  awk -v o="$o" -v what="$([ "$f" = solver_r ] && echo reflection || echo refraction)" \
    '{c += $(4+o); sol += $(6+o) * $(4+o); st += $(9+o) * $(4+o); cv += $(14+o) * $(4+o); tr += $(18+o) * $(4+o); cut += substr($(23+o), 2); fs += $(25+o) * $(4+o)}
    END {if (c > 0) printf "manifold %s: %.0f connections a frame, %.3f solutions each, %.2f Newton steps a solve, %.1f%% of solves converged, %.3f Bernoulli trials a connection, %d cut, %.1f%% of first seeds converged\n", what, c / NR, sol / c, st / c, cv / c, tr / c, cut, fs / c}' "$T/$f"
done
