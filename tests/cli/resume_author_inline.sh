# watercast author --resume covers patches named nowhere (docs/reliability.md "Resume"): the
# surface's source is a blend of an inline {"op": "patch"} and a crop of another, no named
# source at all. A run killed mid-way resumes when nothing changed; after one frame of the
# first patch, or the nested one's patch.json, is touched, --resume is refused (exit
# 1, one line naming the inputs) and the partial folder is kept.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/resume_lib.bash"

need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
make_patch "$T/p/a" 40 32 40 10 1 && make_patch "$T/p/b" 40 32 40 10 2 || { bad "make_patch"; finish; }
cat >"$T/scene.json" <<'JSON'
{
  "surface": {"source": {"op": "blend", "axis": "x", "overlap": 8,
                         "inputs": [{"op": "patch", "path": "p/a"},
                                    {"op": "crop", "x": 0, "y": 0,
                                     "input": {"op": "patch", "path": "p/b"}}]},
              "base": {"type": "rectangle", "size": [6, 3]},
              "height_scale": 0.1, "subdivision": 2}
}
JSON
run() { "$WATERCAST" author "$T/scene.json" -o "$T/out" --quiet "$@"; }

if kill_midway "$T/out" 40 'surface.*.ply' -- "$WATERCAST" author "$T/scene.json" -o "$T/out" --quiet; then
  ok "killed with $KILLED_AT of 40 frames written"
  run --resume >/dev/null 2>"$T/err" && ok "unchanged inputs: --resume ran" || bad "--resume: $(cat "$T/err")"
else
  bad "could not kill the run mid-way"
fi

for f in a/frame.0007.exr b/patch.json; do
  if kill_midway "$T/out" 40 'surface.*.ply' -- "$WATERCAST" author "$T/scene.json" -o "$T/out" --quiet; then
    touch -d "+5 seconds" "$T/p/$f"
    expect_error 1 "inputs changed since the interrupted run (inputs)" -- \
      "$WATERCAST" author "$T/scene.json" -o "$T/out" --quiet --resume
    [ -d "$(partial "$T/out")" ] && ok "touched $f: the partial folder kept" ||
      bad "touched $f: partial folder gone"
    rm -rf "$(partial "$T/out")"
  else
    bad "could not kill the run mid-way (touching $f)"
  fi
done
no_leftovers "$T"
finish
