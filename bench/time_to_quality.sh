#!/usr/bin/env bash
# Time to quality against Cycles (issue 24, docs/rendering.md "Time to quality"): the sky-lit
# lake (the real patch of tests/cli/render_lib.bash, no sun, the default sky, photoreal,
# max_depth 8, WxH) rendered by watercast at W_SPP and, exported (`watercast export --to
# blender`), by Cycles at C_SPP, each twice with independent seeds, the renderers interleaved,
# ROUNDS rounds. For an unbiased renderer the mean squared difference of two independent renders
# is twice one render's mean squared error against its own converged image, so each renderer's
# relative RMSE (RMSE / image mean, of the luminance) against its own converged reference is
# sqrt(mean((a - b)^2) / 2) / mean, with no reference of finite noise in it. Times: the frame's
# render time (watercast: the summary line's seconds, authoring the frame included; Cycles:
# Blender's "Time:" less its "Saving:", the scene's sync and BVH included, Blender's start and
# the scene's load not). The time to reach a target relative RMSE E is t (e / E)^2 (error as
# 1/sqrt(samples), checked by the two renders of each at W_SPP / 4 and C_SPP / 4 in the first
# round); printed for 3% and 1%, with the ratio watercast / Cycles.
# Usage: bench/time_to_quality.sh [WATERCAST] [WxH] [W_SPP] [C_SPP] [ROUNDS]
#        (defaults: build/bin/watercast, 240x135, 256, 64, 2)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
res=${2:-240x135}
wspp=${3:-256}
cspp=${4:-64}
rounds=${5:-2}
[ -x "$wc_bin" ] || { echo "time_to_quality: no program $wc_bin (build it first)" >&2; exit 1; }
command -v blender >/dev/null || { echo "time_to_quality: needs blender (Cycles)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "time_to_quality: needs oiiotool" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
. bench/sky_lit_lake.bash
sky_lit_lake "$T/s"
for seed in 1 2; do
  python3 - "$T/s/scene.json" "$T/s/sky$seed.json" "$seed" "$res" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
w, h = sys.argv[4].split("x")
s["render"].update({"seed": int(sys.argv[3]), "resolution": [int(w), int(h)]})
json.dump(s, open(sys.argv[2], "w"))
PY
  "$wc_bin" --quiet export "$T/s/sky$seed.json" --to blender -o "$T/cy$seed" --frames 2-2 >/dev/null
done
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); $res; watercast $wspp spp, Cycles $cspp spp"
wc_run() {  # SPP SEED TAG
  "$wc_bin" render "$T/s/sky$2.json" -o "$T/w$3.$2.####.exr" --frames 2 --spp "$1" 2>/dev/null >"$T/w.log"
  echo "watercast $1 $3 $2 $(sed -n 's/^frame 2: \([0-9.]*\) s,.*/\1/p' "$T/w.log")" >>"$T/times"
  oiiotool --dumpdata "$T/w$3.$2.0002.exr" >"$T/w$3.$2.txt"
}
cy_run() {  # SPP SEED TAG
  blender -b --factory-startup --python "$T/cy$2/load.py" -- --render-frame 2 --samples "$1" \
    --output "$T/c$3.$2.0002.exr" >"$T/c.log" 2>&1
  local t
  t=$(python3 -c '
import re, sys
m = re.findall(r"^ ?Time: (\d+):([\d.]+) \(Saving: (\d+):([\d.]+)\)", open(sys.argv[1]).read(), re.M)
if not m: sys.exit("no Time: line in the Blender log")
a, b, c, d = m[-1]
print(f"{int(a) * 60 + float(b) - int(c) * 60 - float(d):.3f}")' "$T/c.log")
  echo "cycles $1 $3 $2 $t" >>"$T/times"
  oiiotool --dumpdata "$T/c$3.$2.0002.exr" >"$T/c$3.$2.txt"
}
for r in $(seq 1 "$rounds"); do
  for seed in 1 2; do
    wc_run "$wspp" "$seed" "r$r"
    cy_run "$cspp" "$seed" "r$r"
  done
  if [ "$r" = 1 ]; then
    for seed in 1 2; do
      wc_run $((wspp / 4)) "$seed" q
      cy_run $((cspp / 4)) "$seed" q
    done
  fi
done
python3 - "$T" "$rounds" <<'PY'
import math, sys
T, R = sys.argv[1], int(sys.argv[2])
sys.path.insert(0, "bench")
from dump_luminance import luminance as lum
def rel(prefix, tag):
    a, b = lum(f"{T}/{prefix}{tag}.1.txt"), lum(f"{T}/{prefix}{tag}.2.txt")
    mean = (sum(a) + sum(b)) / (2 * len(a))
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / len(a) / 2) / mean, mean
times = {}
for line in open(f"{T}/times"):
    who, spp, tag, seed, t = line.split()
    times.setdefault((who, tag), []).append(float(t))
res = {}
for who, p in (("watercast", "w"), ("cycles", "c")):
    errs, ts = [], []
    for r in range(1, R + 1):
        e, mean = rel(p, f"r{r}")
        errs.append(e)
        ts += times[(who, f"r{r}")]
    tq = sum(times[(who, "q")]) / 2
    eq, _ = rel(p, "q")
    e = math.sqrt(sum(x * x for x in errs) / len(errs))
    t = sorted(ts)[len(ts) // 2]
    res[who] = (t, e)
    print(f"{who:9s} image mean {mean:.4f}; full spp: relative RMSE {e:.4f} (rounds {' '.join(f'{x:.4f}' for x in errs)}), "
          f"frame {t:.2f} s (median of {' '.join(f'{x:.2f}' for x in ts)}); quarter spp: {eq:.4f} in {tq:.2f} s "
          f"(ratio {eq / e:.2f}, 1/sqrt(N): 2)")
for target in (0.03, 0.01):
    tw = res["watercast"][0] * (res["watercast"][1] / target) ** 2
    tc = res["cycles"][0] * (res["cycles"][1] / target) ** 2
    print(f"to {target * 100:.0f}%: watercast {tw:.1f} s, Cycles {tc:.1f} s: ratio {tw / tc:.2f}")
PY
