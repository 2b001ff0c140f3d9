# Bad scene files for watercast author (docs/scenes.md): wrong types, unknown keys, missing
# files, an overlap wider than a patch, patches of different fps... each is one error line
# naming the file and the field, exit status 1, and no output folder is left behind.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"

need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
make_patch "$T/p/a" 24 16 4 10 1 && make_patch "$T/p/b" 24 16 4 10 2 && make_patch "$T/p/fast" 24 16 4 25 3 ||
  { bad "make_patch"; finish; }
mkdir -p "$T/p/broken" && echo '{"format": "watercast-patch", "version": 1, "width": -3}' >"$T/p/broken/patch.json"
printf 'v 0 0 0\n' >"$T/duck.obj"

# scene NAME JSON: writes $T/NAME.json.
scene() { printf '%s\n' "$2" >"$T/$1.json"; }
# bad_scene NAME PATTERN: author must fail with exit 1 naming PATTERN and leave no $T/out_NAME.
bad_scene() {
  expect_error 1 "$T/$1.json: $2" -- "$WATERCAST" author "$T/$1.json" -o "$T/out_$1" --quiet
  [ ! -e "$T/out_$1" ] || bad "$1: output folder left behind"
}

ok_src='"sources": {"a": "p/a", "b": "p/b", "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 6}}'
scene good "{ $ok_src, \"surface\": {\"source\": \"ab\"} }"
"$WATERCAST" author "$T/good.json" -o "$T/out_good" --quiet && ok "the good scene authors" || bad "good scene failed"

scene type_number "{ $ok_src, \"surface\": {\"source\": \"ab\", \"height_scale\": \"tall\"} }"
bad_scene type_number "surface.height_scale: expected a number"
scene type_overlap '{"sources": {"a": "p/a", "b": "p/b", "ab": {"op": "blend", "inputs": ["a", "b"], "overlap": "wide"}}, "surface": {"source": "ab"}}'
bad_scene type_overlap "sources.ab.overlap: expected an integer"
scene type_layers "{ $ok_src, \"surface\": {\"source\": \"ab\", \"foam\": {\"layers\": [{\"source\": \"a\"}, {\"source\": \"b\", \"opacity\": \"half\"}]}} }"
bad_scene type_layers "surface.foam.layers[1].opacity: expected a number"
scene type_array "{ $ok_src, \"surface\": {\"source\": \"ab\", \"position\": [0, 0]} }"
bad_scene type_array "surface.position: expected [x, y, z]"
scene type_top '[1, 2, 3]'
bad_scene type_top "(top level): expected an object"

scene unknown_top "{ $ok_src, \"surface\": {\"source\": \"ab\"}, \"colour\": \"blue\" }"
bad_scene unknown_top "colour: unknown key"
scene unknown_nested "{ $ok_src, \"surface\": {\"source\": \"ab\", \"base\": {\"type\": \"rectangle\", \"sise\": [1, 1]}} }"
bad_scene unknown_nested "surface.base.sise: unknown key"
scene unknown_op '{"sources": {"a": "p/a", "x": {"op": "twirl", "input": "a"}}, "surface": {"source": "a"}}'
bad_scene unknown_op "sources.x.op: unknown operation 'twirl'"

scene missing_patch '{"sources": {"a": "p/nowhere"}, "surface": {"source": "a"}}'
bad_scene missing_patch "sources.a: no such patch folder"
scene missing_patch2 '{"sources": {"a": {"op": "patch", "path": "p/nowhere"}}, "surface": {"source": "a"}}'
bad_scene missing_patch2 "sources.a.path: no such patch folder"
scene broken_patch '{"sources": {"a": "p/broken"}, "surface": {"source": "a"}}'
bad_scene broken_patch "sources.a: $T/p/broken/patch.json: width"
scene missing_model "{ $ok_src, \"surface\": {\"source\": \"ab\"}, \"objects\": [{\"type\": \"floating\", \"model\": \"goose.obj\", \"start\": [1, 1]}] }"
bad_scene missing_model "objects[0].model: no such file"
scene missing_surface "{ $ok_src }"
bad_scene missing_surface "surface: missing"
scene missing_name '{"sources": {"a": "p/a"}, "surface": {"source": "lake"}}'
bad_scene missing_name "surface.source: no source named 'lake'"

scene wide_overlap '{"sources": {"a": "p/a", "b": "p/b", "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 30}}, "surface": {"source": "ab"}}'
bad_scene wide_overlap "sources.ab.overlap: 30 px is wider than inputs[1] (24 px wide)"
scene wide_overlap_y '{"sources": {"a": "p/a", "b": "p/b", "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "y", "overlap": 17}}, "surface": {"source": "ab"}}'
bad_scene wide_overlap_y "sources.ab.overlap: 17 px is wider than inputs[1] (16 px high)"
scene fps '{"sources": {"a": "p/a", "f": "p/fast", "af": {"op": "blend", "inputs": ["a", "f"], "overlap": 6}}, "surface": {"source": "af"}}'
bad_scene fps "sources.af.inputs[1]: runs at 25 fps, inputs[0] at 10 fps"
scene fps_composite '{"sources": {"a": "p/a", "f": "p/fast", "c": {"op": "composite", "base": "a", "inner": {"op": "crop", "input": "f", "x": 0, "y": 0, "width": 8, "height": 8}, "x": 2, "y": 2}}, "surface": {"source": "c"}}'
bad_scene fps_composite "sources.c.inner: runs at 25 fps, base at 10 fps"
scene fps_scene "{ $ok_src, \"fps\": 24, \"surface\": {\"source\": \"ab\"} }"
bad_scene fps_scene "fps: the scene says 24"
scene frames "{ $ok_src, \"frames\": \"2-9\", \"surface\": {\"source\": \"ab\"} }"
bad_scene frames "frames: 2-9 is past the end of surface.source (4 frames)"
scene crop '{"sources": {"a": "p/a", "c": {"op": "crop", "input": "a", "x": 20, "y": 0, "width": 10}}, "surface": {"source": "c"}}'
bad_scene crop "sources.c.width: expected an integer in [1, 4]"
scene fold "{ $ok_src, \"surface\": {\"source\": \"ab\", \"base\": {\"type\": \"strip\", \"path\": [[0, 0], [1, 1], [2, 0]], \"width\": 5}} }"
bad_scene fold "surface.base.width: a strip 5 wide folds over itself"

printf '{"sources": {"a": "p/a",}, "surface": {"source": "a"}}\n' >"$T/malformed.json"
expect_error 1 "$T/malformed.json: malformed JSON" -- "$WATERCAST" author "$T/malformed.json" -o "$T/out_malformed"
[ ! -e "$T/out_malformed" ] || bad "malformed: output left"
no_leftovers "$T"
finish
