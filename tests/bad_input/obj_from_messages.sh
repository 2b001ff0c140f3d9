# OBJ text, render --from and messages (docs/reliability.md "OBJ models", issue 20 items 6, 9,
# 11): OBJ coordinates nan/inf/1e39/a word and a relative index before the first vertex are
# refused with the line and the index as written, a missing, folder or material-less mtllib is
# refused, a valid OBJ with its MTL renders; `render --from DIR` of a folder authored from a
# scene with another subdivision is refused naming surface.subdivision (1 there, 2 here), while
# other render settings are accepted; a camera looking straight down without `up` says the
# default up is parallel to it; an int flag value past 2^31 says out of range.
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

# OBJ text.
obj() { printf "$2" >"$T/s/$1.obj"; bad_key set "[{\"model\": \"$1.obj\"}]" "$3"; rm -f "$T/s/$1.obj"; }
obj nan 'v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' "nan.obj: line 1: coordinate 'nan' is not a finite number"
obj inf 'v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n' "line 2: coordinate 'inf'"
obj big 'v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n' "line 3: coordinate '1e39'"
obj word 'v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n' "line 2: coordinate 'zero'"
obj vn 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 nan\nf 1//1 2//1 3//1\n' "line 4: coordinate 'nan'"
obj neg 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -7\n' "line 4: vertex index -7 out of range (3 vertex(s) before it)"
obj idx0 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n' "line 4: vertex index 0"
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
r "$T/s/e.json" -o "$T/o/red.exr" --frames 1 && [ -f "$T/o/red.exr" ] && ok "a valid OBJ with an MTL renders" ||
  bad "a valid OBJ with an MTL failed"
rm -f "$T/o/red.exr" "$T/s/e.json"

# render --from a folder authored from other settings.
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j["surface"]["subdivision"]=2; json.dump(j, open(sys.argv[2], "w"))' "$S" "$T/s/sub2.json"
"$WATERCAST" --quiet author "$S" -o "$T/s/authored" --frames 1-2 || bad "author failed"
bad_case 1 "surface.subdivision (1 there, 2 here)" -- r "$T/s/sub2.json" --from "$T/s/authored" -o "$T/o/a.exr" --frames 1
r "$S" --from "$T/s/authored" -o "$T/o/from.exr" --frames 1 && [ -f "$T/o/from.exr" ] &&
  ok "render --from the folder of its own scene" || bad "render --from its own scene's folder failed"
# Render settings may differ (they are not the folder's).
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); j["render"]["spp"]=2; json.dump(j, open(sys.argv[2], "w"))' "$S" "$T/s/spp2.json"
r "$T/s/spp2.json" --from "$T/s/authored" -o "$T/o/from2.exr" --frames 1 && ok "render --from with other render settings" ||
  bad "render --from with other render settings refused"
rm -rf "$T/s/authored" "$T/o"/* "$T/s/sub2.json" "$T/s/spp2.json"

# Messages.
bad_key camera '{"position": [0, 0, 3], "look_at": [0, 0, 0]}' \
  "e.json: camera: the default up [0, 0, 1] is parallel to the viewing direction"
bad_case 2 "--resolution: '4294967360' is out of range" -- r "$S" -o "$T/o/a.exr" --resolution 4294967360x36
finish
