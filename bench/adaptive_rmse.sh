#!/usr/bin/env bash
# Adaptive sampling benchmark (docs/rendering.md "Adaptive sampling"): the sky-lit lake of
# bench/sampler_rmse.sh (the real patch of tests/cli/render_lib.bash, no sun, the sky only,
# photoreal, Sobol, max_depth 8) rendered at fixed spp (FIXED, a list) and with
# render.adaptive at each threshold of THRESHOLDS (min_spp 16, at most CAP spp), against a
# converged reference of the same renderer (REF_SPP, its own seed). Prints for each render the
# frame's own seconds (the summary line), the mean samples a pixel, and the relative RMSE of the
# beauty's luminance (RMSE / the reference's image mean); then, for each adaptive render, the
# fixed-spp relative RMSE at its time (interpolated, below) and the ratio. Runs interleave
# fixed and adaptive renders.
# Usage: bench/adaptive_rmse.sh [WATERCAST] [WxH] [REF_SPP] [CAP] ["FIXED"] ["THRESHOLDS"]
#        (defaults: build/bin/watercast, 160x90, 2048, 1024, "32 64 128 256 512", "0.04 0.02 0.01")
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
res=${2:-160x90}
ref_spp=${3:-2048}
cap=${4:-1024}
fixed=${5:-32 64 128 256 512}
thresholds=${6:-0.04 0.02 0.01}
[ -x "$wc_bin" ] || { echo "adaptive_rmse: no program $wc_bin (build it first)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "adaptive_rmse: needs oiiotool" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
. bench/sky_lit_lake.bash
sky_lit_lake "$T/s"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg); $res"
render() {  # NAME SPP SEED [--adaptive T]: the frame's seconds and mean spp into $T/runs
  local name=$1 spp=$2 seed=$3
  shift 3
  "$wc_bin" render "$T/s/scene.json" -o "$T/$name.####.exr" --frames 2 --resolution "$res" \
    --spp "$spp" --seed "$seed" "$@" 2>/dev/null >"$T/$name.log"
  local t n
  t=$(sed -n 's/^frame 2: \([0-9.]*\) s,.*/\1/p' "$T/$name.log")
  n=$(sed -n 's/^frame 2: adaptive .*: \([0-9.]*\) spp a pixel.*/\1/p' "$T/$name.log")
  echo "$name $t ${n:-$spp}" >>"$T/runs"
  oiiotool --dumpdata "$T/$name.0002.exr" >"$T/$name.txt"
}
render ref "$ref_spp" 1000
set -- $thresholds
for s in $fixed; do
  render "fixed$s" "$s" 7
  if [ $# -gt 0 ]; then render "adaptive$1" "$cap" 7 --adaptive "$1"; shift; fi
done
for t in "$@"; do render "adaptive$t" "$cap" 7 --adaptive "$t"; done
python3 - "$T" <<'PY'
import math, sys
T = sys.argv[1]
sys.path.insert(0, "bench")
from dump_luminance import luminance as lum
runs = [l.split() for l in open(f"{T}/runs")]
ref = lum(f"{T}/ref.txt")
mean = sum(ref) / len(ref)
def rel(img):
    return math.sqrt(sum((a - b) ** 2 for a, b in zip(img, ref)) / len(ref)) / mean
rows = {}
for name, t, n in runs:
    if name == "ref":
        print(f"reference: {n} spp, {float(t):.2f} s, image mean {mean:.4f}")
        continue
    img = lum(f"{T}/{name}.txt")
    rows[name] = (float(t), float(n), rel(img))
    print(f"{name:13s} {float(t):6.2f} s  {float(n):7.1f} spp a pixel  relative RMSE {rows[name][2]:.4f}")
# The fixed renders' error against time, interpolated (extrapolated past the ends) in log time
# and log error: Sobol's error falls faster than 1/sqrt(spp) at these counts, so no fixed rate
# is assumed. The reference's own noise is in every error alike (added in quadrature).
fx = sorted((v for k, v in rows.items() if k.startswith("fixed")), key=lambda v: v[0])
times = [v[0] for v in rows.values()]
if min(times) <= 0 or len({v[0] for v in fx}) < len(fx):
    sys.exit("adaptive_rmse: renders too quick to time apart (the summary line's seconds are "
             f"{' '.join(f'{t:.2f}' for t in times)}): use a larger WxH")
def fixed_at(t):
    a, b = (fx[0], fx[1]) if t <= fx[0][0] else (fx[-2], fx[-1])
    for i in range(len(fx) - 1):
        if fx[i][0] <= t <= fx[i + 1][0]:
            a, b = fx[i], fx[i + 1]
    s = (math.log(t) - math.log(a[0])) / (math.log(b[0]) - math.log(a[0]))
    return math.exp(math.log(a[2]) + s * (math.log(b[2]) - math.log(a[2])))
for k, v in rows.items():
    if k.startswith("adaptive"):
        f = fixed_at(v[0])
        print(f"{k}: {v[0]:.2f} s, {v[1]:.1f} spp a pixel, relative RMSE {v[2]:.4f}; fixed spp at "
              f"that time {f:.4f}: adaptive {f / v[2]:.2f}x lower")
PY
