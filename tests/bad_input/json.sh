# Bad-input matrix, JSON: malformed and hostile texts (10^5 levels of nesting, 1e999, empty,
# binary junk, an array or a string instead of an object, truncated, NUL bytes) as patch.json
# (read by info, view and author) and as a scene file (author); then patch.json and scene
# fields with wrong types, unknown keys and values out of range. One error line naming the
# file (and the field), exit 1, no output.
. "$(dirname "$0")/lib.bash"
need_tools
make_patch "$T/p/good" 24 16 4 10 1 || { bad "make_patch"; finish; }
make_hostile_json

# patch_json NAME: a copy of the good patch with patch.json replaced by $T/j/NAME.json.
patch_with_json() {
  rm -rf "$T/p/$1" && cp -r "$T/p/good" "$T/p/$1" && cp "$2" "$T/p/$1/patch.json"
}
# every reader of a patch on PATCH: info, view, author (through a scene), naming PATTERN.
patch_readers() {
  local name=$1 pat=$2
  bad_case 1 "$pat" -- wcast info "$T/p/$name"
  bad_case 1 "$pat" -- wcast view "$T/p/$name" -o "$T/out.png"
  scene_over "s_$name" "p/$name"
  bad_case 1 "$pat" -- wcast author "$T/s_$name.json" -o "$T/out_dir"
  [ ! -e "$T/out.png" ] && [ ! -e "$T/out_dir" ] || bad "$name: output left behind"
}

for j in "$T"/j/*.json; do
  n=$(basename "$j" .json)
  patch_with_json "h_$n" "$j"
  patch_readers "h_$n" "$T/p/h_$n/patch.json: "
  # The same text as a scene file.
  bad_case 1 "$j: " -- wcast author "$j" -o "$T/out_dir"
done
bad_case 1 "nested deeper than" -- wcast author "$T/j/deep_array.json" -o "$T/out_dir"
bad_case 1 "(top level): expected an object" -- wcast author "$T/j/array.json" -o "$T/out_dir"

# patch.json fields: field NAME 'sed expression' PATTERN.
field() {
  patch_with_json "f_$1" "$T/p/good/patch.json"
  sed -i "$2" "$T/p/f_$1/patch.json"
  patch_readers "f_$1" "$T/p/f_$1/patch.json: $3"
}
field huge_width 's/"width": 24/"width": 1e999/' "malformed JSON"
field big_width 's/"width": 24/"width": 1000000/' "width: expected an integer in [1, 32768]"
field big_height 's/"height": 16/"height": 1000000/' "height: expected an integer in [1, 32768]"
field billion_frames 's/"frames": 4/"frames": 1000000000/' "frames: expected an integer in [1, 1048576]"
field neg_frames 's/"frames": 4/"frames": -4/' "frames: expected an integer"
field zero_frames 's/"frames": 4/"frames": 0/' "frames: expected an integer"
field float_width 's/"width": 24/"width": 24.5/' "width: expected an integer"
field string_width 's/"width": 24/"width": "24"/' "width: expected an integer"
field null_height 's/"height": 16/"height": null/' "height: expected an integer"
field array_fps 's/"fps": 10/"fps": [10]/' "fps: expected a number"
field zero_fps 's/"fps": 10/"fps": 0/' "fps: expected a number in"
field format 's/"watercast-patch"/"watercast-scene"/' "format: expected \"watercast-patch\""
field version 's/"version": 1/"version": 2/' "version: unsupported version"
field unknown 's/"method"/"colour": 1, "method"/' "colour: unknown key"
field method_type 's/"method": "synthetic"/"method": 7/' "method: expected a string"
field no_width 's/"width": 24,//' "width: missing"
field metrics 's/"method": "synthetic"/"method": "x", "metrics": {"ed_per_frame": [1, 2]}/' \
  "metrics.ed_per_frame: has 2 values for 4 frames"
field metrics_type 's/"method": "synthetic"/"method": "x", "metrics": []/' "metrics: expected an object"

# Scene fields (more in tests/cli/author_bad_scenes.sh).
scene() { printf '%s\n' "$2" >"$T/$1.json"; }
bad_scene() {
  bad_case 1 "$T/$1.json: $2" -- wcast author "$T/$1.json" -o "$T/out_$1"
  [ ! -e "$T/out_$1" ] || bad "$1: output folder left behind"
}
src='"sources": {"a": "p/good"}'
scene huge "{ $src, \"surface\": {\"source\": \"a\", \"height_scale\": 1e999} }"
bad_scene huge "malformed JSON"
scene big_int "{ $src, \"surface\": {\"source\": \"a\", \"subdivision\": 99999999999999999999} }"
bad_scene big_int "surface.subdivision: "
scene sub_type "{ $src, \"surface\": {\"source\": \"a\", \"subdivision\": \"9\"} }"
bad_scene sub_type "surface.subdivision: expected an integer"
scene sub_neg "{ $src, \"surface\": {\"source\": \"a\", \"subdivision\": -1} }"
bad_scene sub_neg "surface.subdivision: expected an integer in [0, 4]"
scene sub_big "{ $src, \"surface\": {\"source\": \"a\", \"subdivision\": 9} }"
bad_scene sub_big "surface.subdivision: expected an integer in [0, 4]"
scene sources_array '{"sources": ["p/good"], "surface": {"source": "a"}}'
bad_scene sources_array "sources: expected an object"
scene surface_string "{ $src, \"surface\": \"a\" }"
bad_scene surface_string "surface: expected an object"
scene name_number "{ $src, \"name\": 3, \"surface\": {\"source\": \"a\"} }"
bad_scene name_number "name: expected a string"
scene unknown_deep "{ $src, \"surface\": {\"source\": \"a\", \"foam\": {\"layers\": [{\"source\": \"a\", \"colour\": 1}]}} }"
bad_scene unknown_deep "surface.foam.layers[0].colour: unknown key"
scene frames_zero "{ $src, \"frames\": \"0-3\", \"surface\": {\"source\": \"a\"} }"
bad_scene frames_zero "frames: "
scene frames_reversed "{ $src, \"frames\": \"3-1\", \"surface\": {\"source\": \"a\"} }"
bad_scene frames_reversed "frames: "
scene frames_empty "{ $src, \"frames\": \"\", \"surface\": {\"source\": \"a\"} }"
bad_scene frames_empty "frames: "
scene frames_past "{ $src, \"frames\": \"2-99\", \"surface\": {\"source\": \"a\"} }"
bad_scene frames_past "frames: 2-99 is past the end"
scene frames_number "{ $src, \"frames\": 3, \"surface\": {\"source\": \"a\"} }"
bad_scene frames_number "frames: expected a string"
scene nan_word "{ $src, \"surface\": {\"source\": \"a\", \"height_scale\": NaN} }"
bad_scene nan_word "malformed JSON"
scene self_cycle '{"sources": {"a": {"op": "loop", "input": "a", "overlap": 1}}, "surface": {"source": "a"}}'
bad_scene self_cycle "sources.a.input: source 'a' refers to itself"
scene dup_key "{ $src, \"surface\": {\"source\": \"a\"}, \"surface\": {\"source\": \"a\"} }"
"$WATERCAST" --quiet author "$T/dup_key.json" -o "$T/out_dup" >/dev/null 2>&1 &&
  ok "a repeated key: the last one counts (as JSON parsers do)" || bad "dup_key failed"
rm -rf "$T/out_dup"
scene light_zero "{ $src, \"surface\": {\"source\": \"a\"}, \"lights\": [{\"direction\": [0, 0, 0]}] }"
bad_scene light_zero "lights[0].direction: must not be zero"
# Each light type allows its own keys (author/light_settings.cpp's table): a sun's angle on a
# point light is refused, as is a type the table does not have.
scene light_point_angle "{ $src, \"surface\": {\"source\": \"a\"}, \"lights\": [{\"type\": \"point\", \"angle\": 2}] }"
bad_scene light_point_angle "lights[0].angle: unknown key"
scene light_type "{ $src, \"surface\": {\"source\": \"a\"}, \"lights\": [{\"type\": \"spot\"}] }"
bad_scene light_type "lights[0].type: expected \"sun\" or \"point\""
scene model_dir "{ $src, \"surface\": {\"source\": \"a\"}, \"objects\": [{\"type\": \"floating\", \"model\": \"p\", \"start\": [1, 1]}] }"
bad_scene model_dir "objects[0].model: "
scene patch_is_file '{"sources": {"a": "a.json"}, "surface": {"source": "a"}}'
printf '{}' >"$T/a.json"
bad_scene patch_is_file "sources.a: $T/a.json is not a patch folder"
finish
