#!/usr/bin/env bash
# render.clamp's bias (issue 24, docs/rendering.md "Clamp"): the sun-lit lake of
# tests/cli/render_lib.bash (its sun of intensity 3, the sky, photoreal, max_depth 8) rendered
# at SPP with caustics CAUSTICS and render.clamp 0 (off) and each LIMIT; prints each image's
# mean beauty (R, G, B from oiiotool --printstats), its relative difference to the unclamped
# mean, and the brightest pixel.
# Usage: bench/clamp_bias.sh [WATERCAST] [SPP] [CAUSTICS] [WxH] [LIMITS...]
#        (defaults: build/bin/watercast, 256, path, 160x90, 1 3 10)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
spp=${2:-256}
caustics=${3:-path}
res=${4:-160x90}
shift 4 2>/dev/null || shift $#
limits=("$@")
[ ${#limits[@]} -gt 0 ] || limits=(1 3 10)
[ -x "$wc_bin" ] || { echo "clamp_bias: no program $wc_bin (build it first)" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
render_scene "$T/s" >/dev/null
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for c in 0 "${limits[@]}"; do
  python3 - "$T/s/scene.json" "$T/s/c$c.json" "$c" "$caustics" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["render"].update({"max_depth": 8, "clamp": float(sys.argv[3]), "caustics": sys.argv[4]})
json.dump(s, open(sys.argv[2], "w"))
PY
  "$wc_bin" --quiet render "$T/s/c$c.json" -o "$T/c$c.####.exr" --frames 2 --resolution "$res" \
    --spp "$spp" --seed 1
  oiiotool "$T/c$c.0002.exr" --ch R,G,B --printstats 2>&1 |
    awk -v c="$c" '/Stats Avg/ {m = ($3 + $4 + $5) / 3} /Stats Max/ {x = $3; if ($4 > x) x = $4; if ($5 > x) x = $5}
      END {printf "%s %.6f %.4g\n", c, m, x}' >>"$T/means"
done
awk -v spp="$spp" -v ca="$caustics" 'NR == 1 {m0 = $2}
  {printf "caustics %s, %s spp, clamp %s: mean %.5f (%+.2f%% against off), brightest pixel %s\n",
          ca, spp, ($1 == 0 ? "off" : $1), $2, 100 * ($2 / m0 - 1), $3}' "$T/means"
