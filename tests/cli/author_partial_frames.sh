# watercast author -o onto an existing output with a smaller --frames (core/resume_dir.h):
# frames written in pieces, as a render farm writes them (1-6, then 11-15, then 7-10, then
# 3-4 again), give the files of one run over 1-15, byte for byte (objects.json included: the
# floating duck's poses); a piece with a gap (1-3 then 6-7) keeps both and lists them in
# author.json; an output of another scene is refused (one line, nothing changed) unless the
# run writes every frame it holds; --resume says which frames it kept.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/resume_lib.bash"

need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
make_patch "$T/p" 32 24 20 10 1 || { bad "make_patch"; finish; }
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$T/duck.obj"
cat >"$T/scene.json" <<'JSON'
{
  "sources": {"p": "p"},
  "frames": "1-15",
  "surface": {"source": "p", "base": {"type": "rectangle", "size": [3, 2]},
              "height_scale": 0.1, "subdivision": 1},
  "objects": [{"name": "duck", "type": "floating", "model": "duck.obj", "start": [10, 12]}]
}
JSON
run() { "$WATERCAST" --quiet author "$T/scene.json" "$@" >"$T/out" 2>"$T/err"; }

run -o "$T/ref" || { bad "reference run: $(cat "$T/err")"; finish; }
ok "reference run, frames 1-15"

# Pieces, out of order.
run -o "$T/farm" --frames 1-6 || bad "frames 1-6: $(cat "$T/err")"
grep -q "kept" "$T/out" && bad "a new output kept something: $(cat "$T/out")" || ok "a new output keeps nothing"
run -o "$T/farm" --frames 11-15 || bad "frames 11-15: $(cat "$T/err")"
grep -qx "$T/farm: kept frames 1-6 of the existing output, writing 11-15" "$T/out" &&
  ok "11-15 keeps 1-6 and says so" || bad "11-15 said: $(cat "$T/out")"
run -o "$T/farm" --frames 7-10 || bad "frames 7-10: $(cat "$T/err")"
grep -qx "$T/farm: kept frames 1-6, 11-15 of the existing output, writing 7-10" "$T/out" &&
  ok "7-10 keeps 1-6, 11-15" || bad "7-10 said: $(cat "$T/out")"
run -o "$T/farm" --frames 3-4 || bad "frames 3-4 again: $(cat "$T/err")"
grep -qx "$T/farm: kept frames 1-2, 5-15 of the existing output, writing 3-4" "$T/out" &&
  ok "3-4 again replaces 3-4 only" || bad "3-4 said: $(cat "$T/out")"
n=$(ls "$T/farm" | grep -c '^surface\.[0-9]*\.ply$')
[ "$n" = 15 ] && ok "15 surface files" || bad "$n surface files"
diffs=0
for f in "$T/ref"/*; do
  same_file "$f" "$T/farm/$(basename "$f")" || { bad "$(basename "$f") differs from the one-run output"; diffs=$((diffs + 1)); }
done
[ "$diffs" = 0 ] && ok "pieces 1-6, 11-15, 7-10, 3-4 = one run over 1-15 ($(ls "$T/ref" | wc -l) files, objects.json included)"

# A gap: both pieces kept, author.json lists them; objects.json covers the span.
run -o "$T/gap" --frames 1-3 && run -o "$T/gap" --frames 6-7 || bad "gap runs: $(cat "$T/err")"
python3 - "$T/gap" "$T/ref" <<'PY' && ok "gap: frames 1-7 with 1-3, 6-7 present; poses of 1-7 as in one run" || bad "gap: author.json / objects.json"
import json, sys
a = json.load(open(sys.argv[1] + "/author.json"))
assert a["frames"] == [1, 7], a["frames"]
assert a["frames_present"] == [[1, 3], [6, 7]], a["frames_present"]
o = json.load(open(sys.argv[1] + "/objects.json"))
r = json.load(open(sys.argv[2] + "/objects.json"))
assert o["frames"] == [1, 7]
assert o["objects"][0]["frames"] == r["objects"][0]["frames"][:7]
PY
[ ! -e "$T/gap/surface.0004.ply" ] && [ -e "$T/gap/surface.0006.ply" ] && [ -e "$T/gap/foam.0003.exr" ] &&
  ok "gap: frames 4-5 absent, 1-3 and 6-7 there" || bad "gap files: $(ls "$T/gap" | tr '\n' ' ')"

cmp -s "$T/ref/.watercast-frames.json" "$T/farm/.watercast-frames.json" &&
  ok "the folders' records are the same (frames 1-15)" || bad "records differ"

# The scene edited in place: refused unless every frame is written again.
sed -i 's/"height_scale": 0.1/"height_scale": 0.2/' "$T/scene.json"
before=$(cd "$T/farm" && md5sum * | md5sum)
expect_error 1 "holds frames 1-15 of other inputs (scene_content); this run writes 2-3 only" -- \
  "$WATERCAST" --quiet author "$T/scene.json" -o "$T/farm" --frames 2-3
[ "$(cd "$T/farm" && md5sum * | md5sum)" = "$before" ] && ok "the refused run changed nothing" || bad "the output changed"
"$WATERCAST" --quiet author "$T/scene.json" -o "$T/farm" --frames 1-15 >"$T/out" 2>"$T/err" &&
  ! cmp -s "$T/farm/surface.0002.ply" "$T/ref/surface.0002.ply" &&
  ok "writing every frame replaces it as a whole" || bad "full run of the other scene: $(cat "$T/err")"

# --resume says which frames it kept (a run killed in the middle).
cat >"$T/long.json" <<'JSON'
{"sources": {"p": "p"}, "frames": "1-20",
 "surface": {"source": "p", "base": {"type": "rectangle", "size": [3, 2]}, "height_scale": 0.1, "subdivision": 3}}
JSON
if kill_midway "$T/res" 20 'surface.*.ply' -- "$WATERCAST" author "$T/long.json" -o "$T/res" --quiet; then
  "$WATERCAST" --quiet author "$T/long.json" -o "$T/res" --resume >"$T/out" 2>"$T/err" || bad "--resume: $(cat "$T/err")"
  line=$(grep '^resume:' "$T/out")
  python3 - "$line" "$KILLED_AT" <<'PY' && ok "--resume: $line" || bad "--resume said: $(cat "$T/out") (killed at $KILLED_AT frames)"
import re, sys
m = re.fullmatch(r"resume: kept frames (.*) \((.*) written anew\)", sys.argv[1])
def frames(s):
    out = []
    for part in s.split(", "):
        a, _, b = part.partition("-")
        out += range(int(a), int(b or a) + 1)
    return out
kept, anew = frames(m.group(1)), frames(m.group(2))
assert len(kept) == int(sys.argv[2]), (kept, sys.argv[2])
assert sorted(kept + anew) == list(range(1, 21))
PY
else
  bad "could not kill the run in the middle"
fi
finish
