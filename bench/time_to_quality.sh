#!/usr/bin/env bash
# Time to quality against Cycles (issue 24, docs/rendering.md "Time to quality"). SCENE=sky (the
# default): the sky-lit lake (the real patch of tests/cli/render_lib.bash, no sun, the default
# sky, photoreal, max_depth 8, WxH); SCENE=sun: the sun-lit shallow lake (bench/sun_lit_lake.bash:
# a 0.53 degree sun over a sand bed, watercast in `manifold`, Cycles path tracing the exported
# glass, its clamp off). Rendered by watercast at W_SPP and, exported (`watercast export --to
# blender`), by Cycles at C_SPP, each twice with independent seeds, the renderers interleaved,
# ROUNDS rounds. For an unbiased renderer the mean squared difference of two independent renders
# is twice one render's mean squared error against its own converged image, so each renderer's
# relative RMSE (RMSE / image mean, of the luminance) against its own converged reference is
# sqrt(mean((a - b)^2) / 2) / mean, with no reference of finite noise in it. Times: the frame's
# render time (watercast: the summary line's seconds, authoring the frame included; Cycles:
# Blender's "Time:" less its "Saving:", the scene's sync and BVH included, Blender's start and
# the scene's load not); beside them each process's CPU seconds (user + sys, /usr/bin/time), for
# a box shared with other work. The time to reach a target relative RMSE E is t (e / E)^2 (error
# as 1/sqrt(samples), checked by the two renders of each at W_SPP / 4 and C_SPP / 4 in the first
# round); printed for 3% and 1% with the ratio watercast / Cycles, and the error each reaches in
# BUDGET seconds (default 600: ten minutes). Where a renderer's noise is fireflies, the error
# of a short render underestimates a long one's (the rare paths are missed), so the extrapolated
# error at BUDGET is a lower bound of the measured kind.
# Usage: [SCENE=sky|sun] [BUDGET=600] bench/time_to_quality.sh [WATERCAST] [WxH] [W_SPP] [C_SPP] [ROUNDS]
#        (defaults: build/bin/watercast, then sky 240x135 256 64 2; sun 480x270 64 64 1)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
scene=${SCENE:-sky}
budget=${BUDGET:-600}
case "$scene" in
  sky) defaults=(240x135 256 64 2) ;;
  sun) defaults=(480x270 64 64 1) ;;
  *) echo "time_to_quality: SCENE must be sky or sun, not '$scene'" >&2; exit 1 ;;
esac
res=${2:-${defaults[0]}}
wspp=${3:-${defaults[1]}}
cspp=${4:-${defaults[2]}}
rounds=${5:-${defaults[3]}}
[ -x "$wc_bin" ] || { echo "time_to_quality: no program $wc_bin (build it first)" >&2; exit 1; }
command -v blender >/dev/null || { echo "time_to_quality: needs blender (Cycles)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "time_to_quality: needs oiiotool" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
if [ "$scene" = sky ]; then
  . bench/sky_lit_lake.bash
  sky_lit_lake "$T/s"
  base="$T/s/scene.json"
else
  . bench/sun_lit_lake.bash
  sun_lit_lake "$T/s" manifold
  base="$T/s/manifold.json"
fi
for seed in 1 2; do
  python3 - "$base" "$T/s/run$seed.json" "$seed" "$res" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
w, h = sys.argv[4].split("x")
s["render"].update({"seed": int(sys.argv[3]), "resolution": [int(w), int(h)]})
json.dump(s, open(sys.argv[2], "w"))
PY
  "$wc_bin" --quiet export "$T/s/run$seed.json" --to blender -o "$T/cy$seed" --frames 2-2 >/dev/null
done
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); $scene-lit lake, $res; watercast $wspp spp, Cycles $cspp spp"
wc_run() {  # SPP SEED TAG
  /usr/bin/time -f "%U %S" -o "$T/cpu" "$wc_bin" render "$T/s/run$2.json" -o "$T/w$3.$2.####.exr" \
    --frames 2 --spp "$1" 2>/dev/null >"$T/w.log"
  echo "watercast $1 $3 $2 $(sed -n 's/^frame 2: \([0-9.]*\) s,.*/\1/p' "$T/w.log") $(awk '{print $1 + $2}' "$T/cpu")" >>"$T/times"
  oiiotool --dumpdata "$T/w$3.$2.0002.exr" >"$T/w$3.$2.txt"
}
cy_run() {  # SPP SEED TAG
  /usr/bin/time -f "%U %S" -o "$T/cpu" blender -b --factory-startup --python "$T/cy$2/load.py" -- --render-frame 2 --samples "$1" \
    --output "$T/c$3.$2.0002.exr" >"$T/c.log" 2>&1
  local t
  t=$(python3 -c '
import re, sys
m = re.findall(r"^ ?Time: (\d+):([\d.]+) \(Saving: (\d+):([\d.]+)\)", open(sys.argv[1]).read(), re.M)
if not m: sys.exit("no Time: line in the Blender log")
a, b, c, d = m[-1]
print(f"{int(a) * 60 + float(b) - int(c) * 60 - float(d):.3f}")' "$T/c.log")
  echo "cycles $1 $3 $2 $t $(awk '{print $1 + $2}' "$T/cpu")" >>"$T/times"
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
      [ "$scene" = sun ] || cy_run $((cspp / 4)) "$seed" q
    done
  fi
done
python3 - "$T" "$rounds" "$budget" <<'PY'
import math, sys
T, R, budget = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
sys.path.insert(0, "bench")
from dump_luminance import luminance as lum
def rel(prefix, tag):
    a, b = lum(f"{T}/{prefix}{tag}.1.txt"), lum(f"{T}/{prefix}{tag}.2.txt")
    mean = (sum(a) + sum(b)) / (2 * len(a))
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / len(a) / 2) / mean, mean
times, cpus = {}, {}
for line in open(f"{T}/times"):
    who, spp, tag, seed, t, cpu = line.split()
    times.setdefault((who, tag), []).append(float(t))
    cpus.setdefault((who, tag), []).append(float(cpu))
med = lambda v: sorted(v)[len(v) // 2]
res = {}
for who, p in (("watercast", "w"), ("cycles", "c")):
    errs, ts, cs = [], [], []
    for r in range(1, R + 1):
        e, mean = rel(p, f"r{r}")
        errs.append(e)
        ts += times[(who, f"r{r}")]
        cs += cpus[(who, f"r{r}")]
    e = math.sqrt(sum(x * x for x in errs) / len(errs))
    t = med(ts)
    res[who] = (t, e, med(cs))
    print(f"{who:9s} image mean {mean:.4f}; full spp: relative RMSE {e:.4f} (rounds {' '.join(f'{x:.4f}' for x in errs)}), "
          f"frame {t:.2f} s (median of {' '.join(f'{x:.2f}' for x in ts)}; process CPU {med(cs):.1f} s)")
    if (who, "q") in times:
        tq = sum(times[(who, "q")]) / 2
        eq, _ = rel(p, "q")
        print(f"{'':9s} quarter spp: {eq:.4f} in {tq:.2f} s (ratio {eq / e:.2f}, 1/sqrt(N): 2)")
    # The mean of a round's two renders is one render of twice the samples; its error, measured
    # from the same pair, is e / sqrt(2), in the two renders' summed time (no extrapolation).
    print(f"{'':9s} measured: a render of {2 * t:.1f} s of frame time ({2 * med(cs):.1f} CPU s, the pair's mean) "
          f"is at {e / math.sqrt(2) * 100:.2f}% relative RMSE")
for target in (0.03, 0.01):
    tw = res["watercast"][0] * (res["watercast"][1] / target) ** 2
    tc = res["cycles"][0] * (res["cycles"][1] / target) ** 2
    print(f"to {target * 100:.0f}%: watercast {tw:.1f} s, Cycles {tc:.1f} s: ratio {tw / tc:.2f}")
for who in ("watercast", "cycles"):
    t, e, _ = res[who]
    print(f"in {budget:.0f} s of frame time, at 1/sqrt(N): {who} {e * math.sqrt(t / budget) * 100:.2f}% relative RMSE")
PY
