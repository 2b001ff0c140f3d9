# Hostile inputs to render, export and farm (docs/reliability.md "Inputs", issue 20 items 3,
# 6, 9, 11): a device, a pipe, a loop of symbolic links or a dangling link as the scene, a
# model, an HDRI or a texture is refused at once (timeout 10 s: nothing reads a pipe without
# end), one line naming the path; OBJ coordinates nan/inf/1e39 and a relative index before the
# first vertex are refused with the index as written, a missing or material-less mtllib is
# refused; `render --from DIR` of a folder authored from another scene's settings is refused
# naming the difference; a camera looking straight down without `up` says the default up is
# parallel to it; an int flag value past 2^31 says out of range.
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
  bad_case 1 "$3" -- r "$T/s/e.json" -o "$T/o/a.png" --frames 1
  rm -f "$T/s/e.json"
}

# The scene file itself.
mkfifo "$T/fifo.json"
ln -s loop_b.json "$T/loop_a.json" && ln -s loop_a.json "$T/loop_b.json"
ln -s missing.json "$T/dangling.json"
bad_case 1 "/dev/zero: is not a regular file" -- r /dev/zero -o "$T/o/a.png"
bad_case 1 "$T/fifo.json: is not a regular file" -- r "$T/fifo.json" -o "$T/o/a.png"
bad_case 1 "$T/loop_a.json: a loop of symbolic links" -- r "$T/loop_a.json" -o "$T/o/a.png"
bad_case 1 "$T/dangling.json: a symbolic link to a missing file" -- r "$T/dangling.json" -o "$T/o/a.png"
bad_case 1 "/dev/zero: is not a regular file" -- timeout 10 "$WATERCAST" --quiet export /dev/zero --to pov -o "$T/o/x"
bad_case 1 "$T/fifo.json: is not a regular file" -- timeout 10 "$WATERCAST" --quiet farm "$T/fifo.json" -o "$T/o/f.####.png"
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

# OBJ text.
obj() { printf "$2" >"$T/s/$1.obj"; bad_key set "[{\"model\": \"$1.obj\"}]" "$3"; rm -f "$T/s/$1.obj"; }
obj nan 'v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' "nan.obj: line 1: coordinate 'nan' is not a finite number"
obj inf 'v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n' "line 2: coordinate 'inf'"
obj big 'v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n' "line 3: coordinate '1e39'"
obj word 'v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n' "line 2: coordinate 'zero'"
obj vn 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 nan\nf 1//1 2//1 3//1\n' "line 4: coordinate 'nan'"
obj neg 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n' "line 4: vertex index -7 out of range (3 vertex(s) before it)"
obj zero 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n' "line 4: vertex index 0"
obj pos 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' "vertex index 9 out of range"
obj nomtl 'mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' "nomtl.obj: mtllib $T/s/none.mtl: no such file"
head -c 3000 /dev/urandom | tr -d 'n' >"$T/s/garbage.mtl"
obj junk 'mtllib garbage.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' "mtllib $T/s/garbage.mtl: no material (newmtl)"
mkdir -p "$T/s/dir.mtl"
obj dirmtl 'mtllib dir.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' "mtllib $T/s/dir.mtl: is a folder"
# A valid OBJ with its MTL still renders (the checks refuse only what is wrong).
printf 'newmtl red\nKd 1 0 0\n' >"$T/s/red.mtl"
printf 'mtllib red.mtl\nv -0.2 0 0\nv 0.2 0 0\nv 0 0 0.3\nusemtl red\nf 1 2 3\n' >"$T/s/red.obj"
edit set '[{"model": "red.obj", "position": [0, 0, 0.1]}]'
r "$T/s/e.json" -o "$T/o/red.png" --frames 1 && [ -f "$T/o/red.png" ] && ok "a valid OBJ with an MTL renders" ||
  bad "a valid OBJ with an MTL failed"
rm -f "$T/o/red.png" "$T/s/e.json"

# render --from a folder authored from other settings.
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j["surface"]["subdivision"]=2; json.dump(j, open(sys.argv[2], "w"))' "$S" "$T/s/sub2.json"
"$WATERCAST" --quiet author "$S" -o "$T/s/authored" --frames 1-2 || bad "author failed"
bad_case 1 "surface.subdivision (1 there, 2 here)" -- r "$T/s/sub2.json" --from "$T/s/authored" -o "$T/o/a.png" --frames 1
r "$S" --from "$T/s/authored" -o "$T/o/from.png" --frames 1 && [ -f "$T/o/from.png" ] &&
  ok "render --from the folder of its own scene" || bad "render --from its own scene's folder failed"
# Render settings may differ (they are not the folder's).
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j["render"]["spp"]=2; json.dump(j, open(sys.argv[2], "w"))' "$S" "$T/s/spp2.json"
r "$T/s/spp2.json" --from "$T/s/authored" -o "$T/o/from2.png" --frames 1 && ok "render --from with other render settings" ||
  bad "render --from with other render settings refused"
rm -rf "$T/s/authored" "$T/o"/* "$T/s/sub2.json" "$T/s/spp2.json"

# Messages.
bad_key camera '{"position": [0, 0, 3], "look_at": [0, 0, 0]}' \
  "e.json: camera: the default up [0, 0, 1] is parallel to the viewing direction"
bad_case 2 "--resolution: '4294967360' is out of range" -- r "$S" -o "$T/o/a.png" --resolution 4294967360x36
finish
