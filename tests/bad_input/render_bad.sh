# Bad-input matrix, render: a missing or corrupt HDRI, a camera looking along `up`, --spp 0,
# a resolution of 0 or over the limit, an unwritable output, an unknown or unimplemented style,
# an OBJ that fails to parse (set and objects), a bad render key — each one error line naming
# the file and field, exit 1 (2 for a bad flag), and no image left behind.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/../cli/render_lib.bash"
need_tool oiiotool "openimageio-tools"
render_scene "$T/s" || finish
S="$T/s/scene.json"
r() { wcast render "$@"; }
mkdir -p "$T/o"

# edit KEY JSON -> a copy of the scene with one top-level section replaced, as $T/s/e.json.
edit() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j[sys.argv[2]]=json.loads(sys.argv[3]); json.dump(j, open(sys.argv[4], "w"))' "$S" "$1" "$2" "$T/s/e.json"; }
# bad_key KEY JSON MESSAGE: rendering frame 1 of that copy fails with exit 1 and MESSAGE.
bad_key() {
  edit "$1" "$2"
  bad_case 1 "$3" -- r "$T/s/e.json" -o "$T/o/a.png" --frames 1
}

# HDRI: missing, not an image, truncated.
bad_key environment '{"hdri": "sky.exr"}' "environment.hdri: no such file"
printf 'not an image\n' >"$T/s/text.exr"
bad_key environment '{"hdri": "text.exr"}' "text.exr"
oiiotool --pattern noise:type=uniform 64x32 3 -d float -o "$T/s/sky.exr"
head -c 600 "$T/s/sky.exr" >"$T/s/cut.exr"
bad_key environment '{"hdri": "cut.exr"}' "cut.exr"

# A camera looking along up.
bad_key camera '{"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 0, 1]}' \
  "camera.up: must not be parallel"

# Flags.
bad_case 2 "--spp" -- r "$S" -o "$T/o/a.png" --frames 1 --spp 0
bad_case 2 "--resolution" -- r "$S" -o "$T/o/a.png" --frames 1 --resolution 0x36
bad_case 2 "--resolution" -- r "$S" -o "$T/o/a.png" --frames 1 --resolution 100000x36
bad_case 2 "--resolution" -- r "$S" -o "$T/o/a.png" --frames 1 --resolution 64by36
bad_case 2 "--style: unknown style 'oil'" -- r "$S" -o "$T/o/a.png" --frames 1 --style oil
bad_case 2 "--frames" -- r "$S" -o "$T/o/a.####.png" --frames 3-9
bad_case 2 "several frames need ####" -- r "$S" -o "$T/o/a.png" --frames 1-2
bad_case 2 "unknown image type" -- r "$S" -o "$T/o/a.####.bmpx" --frames 1

# Scene keys.
bad_key render '{"style": "oil"}' "e.json: render.style: unknown style 'oil'"
bad_key render '{"resolution": [0, 36]}' "render.resolution[0]"
bad_key render '{"resolution": [20000, 20000]}' "render.resolution"
bad_key render '{"caustics": "glass"}' "render.caustics: unknown value 'glass'"
bad_key render '{"sampler": "halton"}' "render.sampler: unknown value 'halton'"
bad_key render '{"clamp": -2}' "render.clamp"
bad_key render '{"spp": 0}' "render.spp"

# Unwritable output.
bad_case 1 "does not exist" -- r "$S" -o "$T/nowhere/a.png" --frames 1
mkdir -p "$T/ro" && chmod 555 "$T/ro"
if [ "$(id -u)" != 0 ]; then
  bad_case 1 "not writable" -- r "$S" -o "$T/ro/a.png" --frames 1
fi
mkdir -p "$T/o/dir.png"
bad_case 1 "is a folder" -- r "$S" -o "$T/o/dir.png" --frames 1
rmdir "$T/o/dir.png"

# OBJ files that fail to parse: in the set, and as an object's model.
printf 'v 0 0 0\nv 1 0 0\nf 1 2 9\n' >"$T/s/broken.obj"
bad_key set '[{"model": "broken.obj"}]' "e.json: set[0].model: "
printf 'v 0 0 0\nv 1 0 0\n' >"$T/s/empty.obj"
bad_key set '[{"model": "empty.obj"}]' "set[0].model: $T/s/empty.obj: no triangles"
bad_key set '[{"model": "missing.obj"}]' "set[0].model: no such file"
bad_key set '[{"model": "reed.obj", "scale": -1}]' "set[0].scale"
bad_key objects '[{"name": "duck", "type": "floating", "model": "empty.obj", "start": [20, 16]}]' \
  "objects[0].model: "

[ -z "$(ls -A "$T/o")" ] && ok "no image left behind" || bad "left in the output folder: $(ls -A "$T/o")"
finish
