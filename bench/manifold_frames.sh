#!/usr/bin/env bash
# The caustic images of docs/rendering.md "Caustics": the lake of bench/manifold_bench.sh (the
# real patch over 5 x 5 units, sand bed 0.3 below, a sun of intensity 3 and 0.53 degrees, the
# sky) with its ripples at height scale 0.4, seen from 1.9 above: frame 2 with caustics
# "manifold" and "off" (320x180, SPP), and frames 1-4 in manifold mode as a strip (160x90 each,
# half the spp), written to OUT_DIR as caustics_manifold.png, caustics_off.png and
# caustics_strip.png.
# Usage: bench/manifold_frames.sh [WATERCAST] [OUT_DIR] [SPP]  (defaults: build/bin/watercast,
#        docs, 32)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=$(realpath "${1:-build/bin/watercast}")
out=$(realpath "${2:-docs}")
spp=${3:-32}
[ -x "$wc_bin" ] || { echo "manifold_frames: no program $wc_bin (build it first)" >&2; exit 1; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export WATERCAST="$wc_bin" SOURCE_DIR="$PWD"
. tests/cli/render_lib.bash
render_scene "$T/s" >/dev/null
for mode in off manifold; do
  python3 - "$T/s/scene.json" "$T/s/$mode.json" "$mode" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for k in ("objects", "set"):
    s.pop(k, None)
s["surface"]["base"] = {"type": "rectangle", "size": [5, 5]}
s["surface"]["height_scale"] = 0.4
s["camera"] = {"position": [0.2, -1.6, 1.9], "look_at": [0.2, 0.1, -0.3], "fov": 40}
s["lights"] = [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3, "angle": 0.53}]
s["environment"] = {"ground_depth": 0.3, "ground_color": [0.76, 0.66, 0.48]}
s["render"] = {"max_depth": 8, "caustics": sys.argv[3], "exposure": -0.7}
json.dump(s, open(sys.argv[2], "w"))
PY
  "$wc_bin" render "$T/s/$mode.json" -o "$out/caustics_$mode.png" --frames 2 --resolution 320x180 \
    --spp "$spp" 2>/dev/null
done
"$wc_bin" render "$T/s/manifold.json" -o "$T/f.####.png" --frames 1-4 --resolution 160x90 \
  --spp $((spp / 2)) 2>/dev/null
oiiotool "$T/f.0001.png" "$T/f.0002.png" "$T/f.0003.png" "$T/f.0004.png" --mosaic:pad=2 4x1 \
  -o "$out/caustics_strip.png"
