# Render's outputs (docs/reliability.md "Locks", issue 20 items 4, 8, 10, 7): a second render
# of frames a running render is writing is refused before any work, one line naming the frame
# and "another watercast is writing it", while a render of other frames of the same pattern
# (as a farm's tasks) runs beside it; the lock file goes when the last one ends. Two runs of
# # in -o are refused. A 249-character file name (legal) renders, its temporary shortened to
# fit; a 256-character one is refused before the frame renders. exr_half with a light of 1e6
# writes no Inf: the samples are clamped to 65504, with one warning naming the file.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/../cli/render_lib.bash"
need_tool oiiotool "openimageio-tools"
render_scene "$T/s" || finish
S="$T/s/scene.json"
mkdir -p "$T/o"

# The lock. A (frames 1-2 at 300 spp on one thread, ~1 s of CPU) runs in the background.
"$WATERCAST" --quiet --threads 1 render "$S" -o "$T/o/a.####.exr" --frames 1-2 --spp 300 >"$T/a.out" 2>&1 &
pa=$!
for _ in $(seq 1 100); do [ -e "$T/o/.watercast.lock" ] && break; sleep 0.05; done
[ -e "$T/o/.watercast.lock" ] && ok "the running render holds $T/o/.watercast.lock" || bad "no lock file"
# B: frames 2-3 overlap A's frame 2.
wcast render "$S" -o "$T/o/a.####.exr" --frames 2-3 --spp 2 >"$T/b.out" 2>"$T/b.err"
rb=$?
if [ "$rb" = 1 ] && [ "$(wc -l <"$T/b.err")" = 1 ] &&
  grep -q "^watercast: error: $T/o/a.0002.exr: another watercast is writing it" "$T/b.err"; then
  ok "an overlapping render is refused: $(cat "$T/b.err")"
else
  bad "an overlapping render: exit $rb, $(head -c 300 "$T/b.err")"
fi
[ ! -e "$T/o/a.0003.exr" ] && ok "the refused render wrote nothing" || bad "the refused render wrote frame 3"
# C: frames 3-4, none of A's, while A runs.
running=no
kill -0 $pa 2>/dev/null && running=yes
wcast render "$S" -o "$T/o/a.####.exr" --frames 3-4 --spp 2 >"$T/c.out" 2>&1 &&
  [ -f "$T/o/a.0004.exr" ] && ok "a render of other frames runs beside it (A running: $running)" ||
  bad "a render of other frames failed: $(cat "$T/c.out")"
[ "$running" = yes ] || bad "the first render ended before the others started (raise its spp)"
wait $pa && ok "the first render completed" || bad "the first render failed: $(cat "$T/a.out")"
[ ! -e "$T/o/.watercast.lock" ] && ok "the lock file is gone after the last render" ||
  bad "the lock file is left behind"
no_leftovers "$T/o"
# Frames 1-2 are A's (400 spp), none of B's: the same settings hash as a --resume of A skips.
"$WATERCAST" render "$S" -o "$T/o/a.####.exr" --frames 1-2 --spp 300 --resume 2>&1 | grep -q "kept frames 1-2" &&
  ok "frames 1-2 are the first render's (a --resume with its settings keeps them)" || bad "frames 1-2 are not the first render's"
rm -f "$T"/*.out "$T"/*.err
rm -rf "$T/o" && mkdir -p "$T/o"

# Two runs of #.
bad_case 2 "more than one run of #" -- wcast render "$S" -o "$T/o/a.####.b.####.exr" --frames 1
bad_case 2 "more than one run of #" -- wcast farm "$S" -o "$T/o/a.##.b.##.exr" --frames 1

# Long names: 249 characters are written; 256 are refused before any work.
name=$(printf 'n%.0s' $(seq 1 245)).exr
wcast render "$S" -o "$T/o/$name" --frames 1 2>"$T/long.err" && [ -f "$T/o/$name" ] &&
  ok "a 249-character file name renders" || bad "a 249-character file name: $(cat "$T/long.err")"
rm -f "$T/long.err"
no_leftovers "$T/o"
rm -f "$T/o/$name"
name=$(printf 'n%.0s' $(seq 1 252)).exr
bad_case 1 "the file name is too long" -- wcast render "$S" -o "$T/o/$name" --frames 1

# Half floats: a light of 1e6.
python3 - "$S" "$T/s/bright.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["lights"] = [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 1e6}]
j["render"]["exr_half"] = True
json.dump(j, open(sys.argv[2], "w"))
PY
wcast render "$T/s/bright.json" -o "$T/o/h.exr" --frames 1 2>"$T/half.err"
grep -q "^watercast: warning: $T/o/h.exr: [0-9]* pixel(s) brighter than the half-float maximum" "$T/half.err" &&
  [ "$(wc -l <"$T/half.err")" = 1 ] && ok "one warning: $(cat "$T/half.err")" ||
  bad "no clamp warning: $(cat "$T/half.err")"
stats=$(oiiotool --stats "$T/o/h.exr" 2>&1)
inf=$(echo "$stats" | sed -n 's/.*Stats InfCount: *//p')
max=$(echo "$stats" | awk '/Stats Max:/ {print $3; exit}')
if [ -n "$inf" ] && [ -z "$(echo "$inf" | tr -d ' 0')" ] && [ "$max" = 65504.000000 ]; then
  ok "no Inf in the half EXR (InfCount $inf), R's maximum 65504"
else
  bad "half EXR: Inf counts '$inf', R's maximum '$max'"
fi
finish
