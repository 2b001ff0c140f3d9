# The per-shot cache's measurement of docs/farm.md: what a farm task pays before its first
# frame with and without the cache (author/shot_cache.h), on a scene whose surface is a
# damping-corrected blend of two long patches. One frame rendered per process (a task of one
# frame), at a small size so the blend's pass is visible beside the render:
#   no cache            - every process makes the pass (what each task did before the cache);
#   cache, first        - the pass made and the weights written (what `watercast farm` does once);
#   cache, later        - the weights loaded (what every task does).
# Usage: bash tests/farm/measure_cache.sh [BUILD_DIR] [W H FRAMES]   (default: build 256 192 240)
set -u
W=$(realpath "${1:-build}/bin/watercast")
PW=${2:-256} PH=${3:-192} PN=${4:-240}
HERE=$(cd "$(dirname "$0")" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. "$HERE/../cli/author_lib.bash"
cd "$T"
make_patch p/a "$PW" "$PH" "$PN" 24 1 && make_patch p/b "$PW" "$PH" "$PN" 24 2 || exit 1
cat >scene.json <<JSON
{
  "sources": {"a": "p/a", "b": "p/b",
              "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": $((PW / 4))}},
  "surface": {"source": "ab", "base": {"type": "rectangle", "size": [3, 1.3]},
              "height_scale": 0.1, "subdivision": 1},
  "camera": {"position": [0, -3, 2], "look_at": [0, 0, 0], "fov": 45},
  "lights": [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3}]
}
JSON
R=(--resolution 160x90 --spp 4 --seed 1 --threads 1 --frames 7 --quiet)
run() {  # LABEL OUT [env...]
  local label=$1 out=$2
  shift 2
  env "$@" /usr/bin/time -f "%e %U %S %M" -o time.txt "$W" render scene.json -o "$out" "${R[@]}" \
    2>err.txt || { cat err.txt; exit 1; }
  read -r wall user sys rss <time.txt
  printf '%-16s wall %6.2f s  cpu %6.2f s  peak %6d KB  %s\n' "$label" "$wall" \
    "$(awk "BEGIN { print $user + $sys }")" "$rss" "$(grep -o 'shot cache: [a-z]*' err.txt | head -1)"
}
echo "patches ${PW}x${PH}, $PN frames each; blend overlap $((PW / 4)) px; 160x90, 4 spp, 1 thread"
run "no cache" a.png -u WATERCAST_SHOT_CACHE
run "no cache" a2.png -u WATERCAST_SHOT_CACHE
run "cache, first" b.png WATERCAST_SHOT_CACHE="$T/cache"
run "cache, later" c.png WATERCAST_SHOT_CACHE="$T/cache"
run "cache, later" d.png WATERCAST_SHOT_CACHE="$T/cache"
cmp a.png b.png && cmp a.png c.png && cmp a.png d.png && echo "all frames byte-identical"
ls -l cache
uptime
