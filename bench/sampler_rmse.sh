#!/usr/bin/env bash
# Sampler benchmark (issue 24, docs/rendering.md "Samplers"): a sky-lit lake (the real patch of
# tests/cli/render_lib.bash, no sun, the sky only) rendered at SPP samples per pixel with the
# Owen-scrambled Sobol sampler and with the independent PCG sampler, over SEEDS seeds each,
# against a converged reference of the same renderer (REF_SPP, independent sampler, its own
# seed); prints each render's wall time, the RMSE of each (linear EXR beauty, idiff), their
# ratio, and the ratio at equal time (the independent sampler's RMSE scaled by
# sqrt(its time / Sobol's time), the 1/sqrt(time) of independent samples). The times: the
# frames' own seconds (the summary line) of TIME_SPP renders, the two samplers interleaved,
# 3 runs each (a 16-spp command is mostly start-up).
# Usage: bench/sampler_rmse.sh [WATERCAST] [SPP] [SEEDS] [REF_SPP] [WxH] [TIME_SPP]
#        (defaults: build/bin/watercast, 16, 4, 2048, 160x90, 256)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
spp=${2:-16}
seeds=${3:-4}
ref_spp=${4:-2048}
res=${5:-160x90}
time_spp=${6:-256}
[ -x "$wc_bin" ] || { echo "sampler_rmse: no program $wc_bin (build it first)" >&2; exit 1; }
command -v idiff >/dev/null || { echo "sampler_rmse: needs idiff (openimageio-tools)" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
. bench/sky_lit_lake.bash
sky_lit_lake "$T/s"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
render() {  # SAMPLER SPP SEED OUT: prints the wall seconds
  local f="$T/s/scene.$1.json"
  python3 -c "import json,sys; s=json.load(open('$T/s/scene.json')); s['render']['sampler']='$1'; json.dump(s,open('$f','w'))"
  local t0 t1
  t0=$(date +%s.%N)
  "$wc_bin" --quiet render "$f" -o "$4.####.exr" --frames 2 --resolution "$res" --spp "$2" --seed "$3"
  t1=$(date +%s.%N)
  python3 -c "print(f'{$t1 - $t0:.3f}')"
}
echo "reference: independent, $ref_spp spp, $res: $(render independent "$ref_spp" 1000 "$T/ref") s"
# RMSE over the beauty's R, G, B (not the AOV layers the EXR also holds).
rmse() {
  oiiotool "$1" --ch R,G,B -o "$1.rgb.exr" && oiiotool "$2" --ch R,G,B -o "$2.rgb.exr"
  { idiff -abs "$1.rgb.exr" "$2.rgb.exr" 2>/dev/null || true; } |
    sed -n 's/.*RMS error = *\([0-9.e+-]*\).*/\1/p' | head -1
}
for s in sobol independent; do
  for ((k = 0; k < seeds; ++k)); do
    t=$(render "$s" "$spp" "$k" "$T/$s$k")
    e=$(rmse "$T/$s$k.0002.exr" "$T/ref.0002.exr")
    echo "$s seed $k: $t s, RMSE $e"
    echo "$s $t $e" >>"$T/results"
  done
done
for run in 1 2 3; do
  for s in sobol independent; do
    "$wc_bin" render "$T/s/scene.$s.json" -o "$T/t.####.exr" --frames 2 --resolution "$res" \
      --spp "$time_spp" --seed 7 2>/dev/null | sed -n "s/^frame 2: \([0-9.]*\) s.*/$s \1/p" >>"$T/times"
  done
done
python3 - "$T/results" "$spp" "$T/times" "$time_spp" <<'PY'
import math, sys
rows = [l.split() for l in open(sys.argv[1])]
times = [l.split() for l in open(sys.argv[3])]
def stats(name):
    r = [float(e) for n, _, e in rows if n == name]
    t = sorted(float(x) for n, x in times if n == name)
    return t[len(t) // 2], math.sqrt(sum(e * e for e in r) / len(r))
ts, es = stats("sobol")
ti, ei = stats("independent")
print(f"{sys.argv[2]} spp: sobol RMSE {es:.5f}; independent RMSE {ei:.5f}")
print(f"frame time at {sys.argv[4]} spp (median of 3): sobol {ts:.2f} s, independent {ti:.2f} s")
print(f"RMSE ratio independent / sobol at equal spp: {ei / es:.2f}; "
      f"at equal time: {ei * math.sqrt(ti / ts) / es:.2f}")
PY
