# Bad-input matrix, limits: work that would not fit in memory is refused before it starts,
# with what it would need and the limit (core/limits.h; WATERCAST_MEMORY_LIMIT lowers it).
. "$(dirname "$0")/lib.bash"
need_tools
make_patch "$T/p/good" 24 16 4 10 1 || { bad "make_patch"; finish; }

# recon: the whole clip is held in memory (heights, velocities, luminance per frame).
bad_case 2 "--rectify-size 16384,16384: " -- env WATERCAST_MEMORY_LIMIT=1G "$WATERCAST" --quiet \
  recon "$LAKE" -o "$T/out_patch" --rectify 10,10,90,10,90,90,10,90 --rectify-size 16384,16384
grep -q "GiB (limit 1 GiB)" "$T/.stderr" && ok "says how much" || bad "no amount: $(cat "$T/.stderr")"
bad_case 1 "needs" -- env WATERCAST_MEMORY_LIMIT=1M "$WATERCAST" --quiet recon "$LAKE" -o "$T/out_patch"
bad_case 1 "WATERCAST_MEMORY_LIMIT" -- env WATERCAST_MEMORY_LIMIT=lots "$WATERCAST" --quiet \
  recon "$LAKE" -o "$T/out_patch"

# author: subdivision multiplies the vertices by 4 per level; extend can make a huge grid.
printf '{"sources": {"a": "p/good"}, "surface": {"source": "a", "subdivision": 4}}\n' >"$T/sub4.json"
bad_case 1 "$T/sub4.json: surface.subdivision: level 4 of a 24x16 grid needs" -- \
  env WATERCAST_MEMORY_LIMIT=1M "$WATERCAST" --quiet author "$T/sub4.json" -o "$T/out_dir"
printf '{"sources": {"a": "p/good", "e": {"op": "extend", "input": "a", "width": 32768, "height": 32768, "overlap": 4}}, "surface": {"source": "e", "subdivision": 0}}\n' >"$T/huge.json"
bad_case 1 "$T/huge.json: sources.e: a 32768x32768 frame needs" -- \
  "$WATERCAST" --quiet author "$T/huge.json" -o "$T/out_dir"
printf '{"sources": {"a": "p/good"}, "surface": {"source": {"op": "stretch", "input": "a", "x": 1000, "y": 1000}}}\n' >"$T/stretch.json"
bad_case 1 "$T/stretch.json: surface.source: a 24000x16000 frame needs" -- \
  "$WATERCAST" --quiet author "$T/stretch.json" -o "$T/out_dir"
printf '{"sources": {"a": "p/good", "s": {"op": "stretch", "input": "a", "x": 100, "y": 100}}, "surface": {"source": "s", "subdivision": 4}}\n' >"$T/huge_sub.json"
bad_case 1 "$T/huge_sub.json: surface.subdivision: level 4 of a 2400x1600 grid needs" -- \
  "$WATERCAST" --quiet author "$T/huge_sub.json" -o "$T/out_dir"
printf '{"sources": {"a": "p/good"}, "surface": {"source": "a", "foam": {"resolution": [32768, 32768]}}}\n' >"$T/foam.json"
bad_case 1 "$T/foam.json: surface.foam.resolution: " -- \
  env WATERCAST_MEMORY_LIMIT=1G "$WATERCAST" --quiet author "$T/foam.json" -o "$T/out_dir"

# A patch.json that claims a huge frame: refused before any frame is read.
cp -r "$T/p/good" "$T/p/claims"
sed -i 's/"width": 24/"width": 32768/; s/"height": 16/"height": 32768/' "$T/p/claims/patch.json"
printf '{"sources": {"a": "p/claims"}, "surface": {"source": "a"}}\n' >"$T/claims.json"
bad_case 1 "$T/p/claims/patch.json: a 32768x32768 frame needs" -- \
  env WATERCAST_MEMORY_LIMIT=4G "$WATERCAST" --quiet author "$T/claims.json" -o "$T/out_dir"
bad_case 1 "$T/p/claims/patch.json: a 32768x32768 frame needs" -- \
  env WATERCAST_MEMORY_LIMIT=4G "$WATERCAST" --quiet view "$T/p/claims" -o "$T/out.png"
finish
