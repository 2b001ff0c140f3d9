# Sizes refused before any work (docs/reliability.md "Memory", issue 20 items 2 and 5): an
# export.exr_resolution whose maps would not fit the memory limit (3/4 of the machine's, or
# WATERCAST_MEMORY_LIMIT) is refused in well under a second, one line naming the key and the
# amount, nothing written, and the process never grows past 200 MB; the same for a render
# resolution whose film would not fit. `farm` refuses what every task would refuse (a
# resolution over render's limit, a film over the memory limit, an export key) before it
# writes a script, and a farm call that fails leaves no folder behind.
. "$(dirname "$0")/lib.bash"
need_tool oiiotool "openimageio-tools"
make_patch "$T/p/a" 24 16 4 10 1 || { bad "make_patch"; finish; }
scene() {  # NAME EXPORT_JSON RENDER_JSON
  cat >"$T/$1.json" <<JSON
{"sources": {"a": "p/a"},
 "surface": {"source": "a", "base": {"type": "rectangle", "size": [2, 1.5]}, "subdivision": 0},
 "camera": {"position": [0, -3, 2], "look_at": [0, 0, 0]},
 "export": $2, "render": $3}
JSON
}
scene huge '{"exr_resolution": [32768, 32768]}' '{"resolution": [64, 36]}'
scene big '{"exr_resolution": [8192, 8192]}' '{"resolution": [4096, 4096]}'

# timed_case SECONDS MB CODE PATTERN -- command: bad_case, and the run took under SECONDS
# with a peak resident size under MB.
timed_case() {
  local s=$1 mb=$2
  shift 2
  local t0 t1
  t0=$(date +%s.%N)
  bad_case "$@"
  t1=$(date +%s.%N)
  shift 3
  peak_rss_kb "$T/.rss" -- "$@" 2>/dev/null
  local rss
  rss=$(cat "$T/.rss")
  rm -f "$T/.rss"
  if awk -v a="$t0" -v b="$t1" -v s="$s" 'BEGIN {exit !(b - a < s)}' && [ "$rss" -lt $((mb * 1024)) ]; then
    ok "refused in $(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.2f", b - a}') s, peak $((rss / 1024)) MB"
  else
    bad "took $(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}') s, peak $((rss / 1024)) MB"
  fi
}

# 32768^2 maps: about 44 GiB, over any machine this runs on (limit 3/4 of its memory).
timed_case 3 200 1 "huge.json: export.exr_resolution: 32768x32768 maps needs" -- wcast export "$T/huge.json" --to exr -o "$T/out"
timed_case 3 200 1 "export.exr_resolution" -- wcast export "$T/huge.json" --to pov,exr -o "$T/out"
# Under a 1 GiB limit: 8192^2 maps (2.75 GiB) and a 4096^2 film (2 GiB).
export WATERCAST_MEMORY_LIMIT=1G
timed_case 3 200 1 "big.json: export.exr_resolution: 8192x8192 maps needs 2.75 GiB (limit 1 GiB)" -- wcast export "$T/big.json" --to exr -o "$T/out"
mkdir -p "$T/o"
timed_case 3 200 1 "big.json: render.resolution: a 4096x4096 film needs 2 GiB (limit 1 GiB)" -- wcast render "$T/big.json" -o "$T/o/a.png" --frames 1
timed_case 3 200 1 "render.resolution: a 3000x3000 film needs" -- wcast render "$T/huge.json" -o "$T/o/a.png" --frames 1 --resolution 3000x3000
# farm: what the tasks would refuse, before a script is written.
bad_case 1 "render.resolution: a 4096x4096 film needs" -- wcast farm "$T/big.json" -o "$T/o/f.####.png" --frames 1-2
bad_case 1 "export.exr_resolution" -- wcast farm "$T/big.json" --export exr -o "$T/o/x" --frames 1-2
unset WATERCAST_MEMORY_LIMIT
bad_case 2 "--resolution: 16384x16384 over the limit" -- wcast farm "$T/huge.json" -o "$T/o/f.####.png" --resolution 16384x16384
bad_case 2 "--spp" -- wcast farm "$T/huge.json" -o "$T/o/f.####.png" --spp 0
# A farm call that fails leaves no folder: the script's name is a folder.
mkdir -p "$T/f/d/b.farm.sh"
bad_case 1 "$T/f/d/b.farm.sh: is a folder" -- wcast farm "$T/huge.json" -o "$T/f/d/b.####.png" --frames 1-2
[ ! -e "$T/f/d/b.farm" ] && ok "no b.farm/ left behind" || bad "b.farm/ left behind"
# And a good farm call writes its script and log folder.
wcast farm "$T/huge.json" -o "$T/o/f.####.png" --frames 1-2 >/dev/null && [ -f "$T/o/f.farm.sh" ] &&
  [ -d "$T/o/f.farm" ] && ok "a good farm call writes f.farm.sh and f.farm/" || bad "a good farm call failed"
finish
