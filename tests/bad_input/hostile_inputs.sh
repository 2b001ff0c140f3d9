# Hostile input files to render, export and farm (docs/reliability.md "Inputs", issue 20
# items 3 and 11): a device (/dev/zero), a pipe, a loop of symbolic links or a dangling link
# as the scene, a model (set or object), an HDRI or a texture is refused at once (under
# timeout 10 s: nothing reads a pipe or a device without end), one line naming the path and
# what it is.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/../cli/render_lib.bash"
need_tool oiiotool "openimageio-tools"
render_scene "$T/s" || finish
S="$T/s/scene.json"
mkdir -p "$T/o"
r() { timeout 10 "$WATERCAST" --quiet render "$@"; }
edit() { python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j[sys.argv[2]]=json.loads(sys.argv[3]); json.dump(j, open(sys.argv[4], "w"))' "$S" "$1" "$2" "$T/s/e.json"; }
bad_key() {
  edit "$1" "$2"
  bad_case 1 "$3" -- r "$T/s/e.json" -o "$T/o/a.exr" --frames 1
  rm -f "$T/s/e.json"
}

# The scene file itself.
mkfifo "$T/fifo.json"
ln -s loop_b.json "$T/loop_a.json" && ln -s loop_a.json "$T/loop_b.json"
ln -s missing.json "$T/dangling.json"
bad_case 1 "/dev/zero: is not a regular file" -- r /dev/zero -o "$T/o/a.exr"
bad_case 1 "$T/fifo.json: is not a regular file" -- r "$T/fifo.json" -o "$T/o/a.exr"
bad_case 1 "$T/loop_a.json: a loop of symbolic links" -- r "$T/loop_a.json" -o "$T/o/a.exr"
bad_case 1 "$T/dangling.json: a symbolic link to a missing file" -- r "$T/dangling.json" -o "$T/o/a.exr"
bad_case 1 "/dev/zero: is not a regular file" -- timeout 10 "$WATERCAST" --quiet export /dev/zero --to pov -o "$T/o/x"
bad_case 1 "$T/fifo.json: is not a regular file" -- timeout 10 "$WATERCAST" --quiet farm "$T/fifo.json" -o "$T/o/f.####.exr"
# A model, an HDRI, a texture.
mkfifo "$T/s/pipe.obj" "$T/s/pipe.exr" "$T/s/pipe.png"
ln -sf /dev/zero "$T/s/zero.obj"
bad_key set '[{"model": "pipe.obj"}]' "set[0].model: $T/s/pipe.obj: is not a regular file"
bad_key set '[{"model": "zero.obj"}]' "set[0].model: $T/s/zero.obj: is not a regular file"
bad_key objects '[{"name": "d", "type": "floating", "model": "pipe.obj", "start": [20, 16]}]' "objects[0].model"
bad_key environment '{"hdri": "pipe.exr"}' "environment.hdri: $T/s/pipe.exr: is not a regular file"
printf 'newmtl m\nKd 1 1 1\nmap_Kd pipe.png\n' >"$T/s/tex.mtl"
printf 'mtllib tex.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n' >"$T/s/tex.obj"
bad_key set '[{"model": "tex.obj"}]' "$T/s/pipe.png: is not a regular file"

# A patch folder given as a loop of links: its reason, not "no such patch folder".
ln -s loop_q.patch "$T/s/loop_p.patch" && ln -s loop_p.patch "$T/s/loop_q.patch"
bad_key sources '{"lake": "loop_p.patch"}' "sources.lake: $T/s/loop_p.patch: a loop of symbolic links"

finish
