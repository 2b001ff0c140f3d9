# watercast author --resume (docs/reliability.md "Resume"): a run killed with kill -9 in the
# middle leaves only complete files (and hidden temporaries) in .OUT.partial; rerun with
# --resume it gives output identical to an uninterrupted run (every file compared with cmp;
# author.json after removing its wall-clock "seconds"). A scene with temporal statistics
# (loop, blend), random start frames (extend) and objects (a floating duck, an anchored reed),
# and the same without objects.
# Also: --resume after the scene changed is refused and keeps the partial folder; --resume
# with nothing to resume just runs; a run without --resume discards a stale partial folder.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/resume_lib.bash"

need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
make_patch "$T/p/a" 40 32 48 10 1 && make_patch "$T/p/b" 40 32 48 10 2 || { bad "make_patch"; finish; }
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$T/duck.obj"
cat >"$T/scene.json" <<'JSON'
{
  "sources": {"a": "p/a", "b": "p/b",
              "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 8},
              "looped": {"op": "loop", "input": "ab", "overlap": 6},
              "wide": {"op": "extend", "input": "looped", "width": 96, "height": 48,
                       "overlap": 8, "seed": 7, "loop_frames": 0}},
  "surface": {"source": "wide", "base": {"type": "rectangle", "size": [6, 3]},
              "height_scale": 0.1, "subdivision": 2},
  "global_flow": [0.3, 0.1],
  "objects": [{"name": "duck", "type": "floating", "model": "duck.obj", "start": [10, 20]},
              {"name": "reed", "type": "anchored", "model": "duck.obj", "root": [50, 30]}]
}
JSON
frame_files() { ls "$1" 2>/dev/null | grep -c '^surface\.[0-9]*\.ply$'; }

"$WATERCAST" author "$T/scene.json" -o "$T/ref" --frames 3-42 --quiet >/dev/null 2>"$T/err" &&
  ok "uninterrupted run" || { bad "reference run: $(cat "$T/err")"; finish; }
n=$(frame_files "$T/ref")
[ "$n" = 40 ] && ok "40 frames" || bad "$n frames in the reference"

# Killed in the middle (polled: retried when the run was too quick to catch).
if kill_midway "$T/out" 40 'surface.*.ply' -- "$WATERCAST" author "$T/scene.json" -o "$T/out" --frames 3-42 --quiet; then
  ok "killed with $KILLED_AT of 40 frames written"
  check_partial "$T/out" "$T/ref"
  "$WATERCAST" author "$T/scene.json" -o "$T/out" --frames 3-42 --quiet --resume >/dev/null 2>"$T/err" &&
    ok "--resume ran" || bad "--resume: $(cat "$T/err")"
  same_output "$T/ref" "$T/out"
  kept_check "$T/out"
  [ ! -e "$(partial "$T/out")" ] && ok "no partial folder after the resumed run" || bad "partial folder left"
else
  bad "could not kill the run mid-way"
fi

# A scene without objects: the resumed run skips the done frames without reading them.
sed 's/"objects": \[.*/"objects": []/; /"root": \[50, 30\]/d' "$T/scene.json" >"$T/plain.json"
"$WATERCAST" author "$T/plain.json" -o "$T/plain_ref" --frames 3-42 --quiet >/dev/null 2>"$T/err" ||
  bad "plain reference: $(cat "$T/err")"
if kill_midway "$T/plain" 40 'surface.*.ply' -- "$WATERCAST" author "$T/plain.json" -o "$T/plain" --frames 3-42 --quiet; then
  check_partial "$T/plain" "$T/plain_ref"
  "$WATERCAST" author "$T/plain.json" -o "$T/plain" --frames 3-42 --quiet --resume >/dev/null 2>"$T/err" ||
    bad "plain --resume: $(cat "$T/err")"
  same_output "$T/plain_ref" "$T/plain"
  kept_check "$T/plain"
else
  bad "could not kill the run without objects mid-way"
fi

# --resume after the scene changed: refused (exit 1, one line), the partial folder kept.
if kill_midway "$T/chg" 40 'surface.*.ply' -- "$WATERCAST" author "$T/scene.json" -o "$T/chg" --frames 3-42 --quiet; then
  sed 's/"seed": 7/"seed": 8/' "$T/scene.json" >"$T/scene2.json" && cp "$T/scene2.json" "$T/scene.json"
  expect_error 1 "inputs changed since the interrupted run (scene_content)" -- "$WATERCAST" author "$T/scene.json" -o "$T/chg" --frames 3-42 --quiet --resume
  [ -d "$(partial "$T/chg")" ] && ok "the refused resume keeps the partial folder" || bad "partial folder gone"
  expect_error 1 "(frames)" -- "$WATERCAST" author "$T/scene.json" -o "$T/chg" --frames 3-41 --quiet --resume
  # Without --resume the stale partial folder is discarded and the run starts over.
  "$WATERCAST" author "$T/scene.json" -o "$T/chg" --frames 3-6 --quiet >/dev/null 2>"$T/err" &&
    [ "$(frame_files "$T/chg")" = 4 ] && [ ! -e "$(partial "$T/chg")" ] &&
    ok "a run without --resume starts over" || bad "start over: $(cat "$T/err")"
  sed 's/"seed": 8/"seed": 7/' "$T/scene.json" >"$T/scene2.json" && cp "$T/scene2.json" "$T/scene.json"
else
  bad "could not kill the second run mid-way"
fi

# --resume with nothing to resume just runs (a sub-range: identical to the reference's frames).
"$WATERCAST" author "$T/scene.json" -o "$T/fresh" --frames 3-5 --quiet --resume >/dev/null 2>"$T/err" &&
  ok "--resume with nothing to resume runs" || bad "fresh --resume: $(cat "$T/err")"
for t in 0003 0004 0005; do
  cmp -s "$T/ref/surface.$t.ply" "$T/fresh/surface.$t.ply" && cmp -s "$T/ref/foam.$t.exr" "$T/fresh/foam.$t.exr" ||
    bad "frame $t of --frames 3-5 differs from the full run's"
done
no_leftovers "$T"
finish
