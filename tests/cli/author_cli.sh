# watercast author (../shared/docs/interfaces.md "Authored output", docs/scenes.md): the per-frame files,
# PLY header and counts, --frames, atomic replacement, usage errors, and a Blender import.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"

need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
"$WATERCAST" author --help >/dev/null 2>&1 && ok "author --help" || bad "author --help"

make_patch "$T/p/a" 24 16 6 10 1 && make_patch "$T/p/b" 24 16 6 10 2 || { bad "make_patch"; finish; }
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$T/duck.obj"
cat >"$T/scene.json" <<'JSON'
{
  "sources": {"a": "p/a", "b": "p/b",
              "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 6}},
  "surface": {"source": "ab", "base": {"type": "rectangle", "size": [4.1, 1.5]},
              "height_scale": 0.1, "subdivision": 1},
  "global_flow": [0.2, 0],
  "objects": [{"name": "duck", "type": "floating", "model": "duck.obj", "start": [2, 8]}]
}
JSON

# 24 + 24 - 6 = 42 by 16 samples; level 1: (2·41+1)(2·15+1) vertices, 2·4·41·15 triangles.
"$WATERCAST" author "$T/scene.json" -o "$T/out" --quiet 2>"$T/err" && ok "author ran" || { bad "author: $(cat "$T/err")"; finish; }
[ ! -s "$T/err" ] && ok "--quiet prints nothing" || bad "--quiet printed: $(cat "$T/err")"
for t in 0001 0002 0003 0004 0005 0006; do
  [ -f "$T/out/surface.$t.ply" ] && [ -f "$T/out/foam.$t.exr" ] || bad "frame $t files missing"
done
[ -f "$T/out/objects.json" ] && ok "objects.json written" || bad "objects.json missing"
nv=$(ply_vertices "$T/out/surface.0003.ply")
nf=$(ply_faces "$T/out/surface.0003.ply")
[ "$nv" = $((83 * 31)) ] && ok "vertex count $nv" || bad "vertex count $nv, expected $((83 * 31))"
[ "$nf" = $((2 * 4 * 41 * 15)) ] && ok "triangle count $nf" || bad "triangle count $nf"
want_header='ply
format binary_little_endian 1.0
element vertex 2573
property float x
property float y
property float z
property float nx
property float ny
property float nz
property float s
property float t
property float vx
property float vy
property float vz
property float foam
element face 4920
property list uchar int vertex_indices
end_header'
got_header=$(head -c 2000 "$T/out/surface.0001.ply" | tr -d '\0' | sed '/^end_header/q' | grep -v '^comment')
[ "$got_header" = "$want_header" ] && ok "PLY header is exactly the fixed format" || bad "PLY header: $got_header"
size=$(stat -c %s "$T/out/surface.0001.ply")
hdr=$(head -c 2000 "$T/out/surface.0001.ply" | tr -d '\0' | sed '/^end_header/q' | wc -c)
[ "$size" = $((hdr + 2573 * 48 + 4920 * 13)) ] && ok "PLY body size" || bad "PLY size $size, header $hdr"
grep -q '"frames": \[' "$T/out/objects.json" && grep -q '"rotation"' "$T/out/objects.json" &&
  ok "objects.json has frames and rotations" || bad "objects.json content"
no_leftovers "$T"

# --frames onto the same scene's output: those frames replaced, the others kept
# (tests/cli/author_partial_frames.sh); in a new folder: only those frames.
n_before=$(ls "$T/out" | grep -c '^surface\.')
"$WATERCAST" author "$T/scene.json" -o "$T/out" --frames 2-3 --quiet >/dev/null && ok "--frames 2-3" || bad "--frames 2-3"
n=$(ls "$T/out" | grep -c '^surface\.')
[ "$n" = "$n_before" ] && [ -f "$T/out/surface.0002.ply" ] && [ -f "$T/out/surface.0001.ply" ] &&
  ok "$n frames kept after rewriting 2-3" || bad "$n surface files after --frames 2-3 (before: $n_before)"
"$WATERCAST" author "$T/scene.json" -o "$T/part" --frames 2-3 --quiet >/dev/null &&
  [ "$(ls "$T/part" | grep -c '^surface\.')" = 2 ] && [ ! -f "$T/part/surface.0001.ply" ] &&
  ok "--frames 2-3 into a new folder: 2 frames" || bad "--frames 2-3 into a new folder"
"$WATERCAST" author "$T/scene.json" -o "$T/single" --frames 4 --quiet >/dev/null && [ -f "$T/single/surface.0004.ply" ] &&
  ok "--frames 4" || bad "--frames 4"

"$WATERCAST" author "$T/scene.json" -o "$T/slash/" --frames 1 --quiet >/dev/null && [ -f "$T/slash/surface.0001.ply" ] &&
  ok "-o DIR/ (trailing slash)" || bad "-o DIR/"

expect_error 2 "--frames" -- "$WATERCAST" author "$T/scene.json" -o "$T/out_bad" --frames 3-x
expect_error 2 "--frames" -- "$WATERCAST" author "$T/scene.json" -o "$T/out_bad" --frames 0
expect_error 2 "--frames: 5-9 is outside the scene's frames 1-6" -- "$WATERCAST" author "$T/scene.json" -o "$T/out_bad" --frames 5-9
expect_error 2 "" -- "$WATERCAST" author "$T/scene.json"
expect_error 1 "no-such.json" -- "$WATERCAST" author "$T/no-such.json" -o "$T/out_bad"
expect_error 1 "does not exist" -- "$WATERCAST" author "$T/scene.json" -o "$T/nowhere/out"
[ ! -e "$T/out_bad" ] && ok "no output after errors" || bad "output left after errors"

# Blender reads the PLY (its importer; Blender is installed by scripts/setup).
need_tool blender "the PLY import check"
cat >"$T/count.py" <<'PY'
import bpy, sys
path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
if bpy.app.version >= (3, 6, 0):
  bpy.ops.wm.ply_import(filepath=path)  # the C++ importer (Blender 3.6+)
else:
  bpy.ops.import_mesh.ply(filepath=path)  # the Python add-on
obj = bpy.context.selected_objects[0]
print("WATERCAST_VERTICES", len(obj.data.vertices), "POLYGONS", len(obj.data.polygons))
PY
timeout 300 blender -b --factory-startup --python "$T/count.py" -- "$T/out/surface.0002.ply" >"$T/blender.log" 2>&1
got=$(awk '/^WATERCAST_VERTICES/ {print $2, $4}' "$T/blender.log")
[ "$got" = "2573 4920" ] && ok "Blender imports the PLY: $got vertices, triangles" ||
  bad "Blender import: '$got' ($(tail -5 "$T/blender.log"))"
finish
