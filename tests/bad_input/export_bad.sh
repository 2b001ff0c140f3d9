# Bad input to `watercast export` (docs/export.md): each case is one error line naming the
# culprit, exit status 2 (usage) or 1, and nothing left behind (no output, no temporary, no
# partial folder): an unknown --to, an empty --to item, no --to, a frame range outside the
# scene, an unwritable or missing output folder, a vdb voxel size of 0, one that gives more
# voxels than export.vdb_max_voxels, an unknown pov_surface, a height_field on a disc.
. "$(dirname "$0")/lib.bash"
need_tool oiiotool "openimageio-tools"
make_patch "$T/p/a" 24 16 4 10 1 || { bad "make_patch"; finish; }
RECT='{"type": "rectangle", "size": [2, 1.5]}'
scene() {  # NAME EXPORT_JSON [BASE_JSON]
  local base=${3:-$RECT}
  cat >"$T/$1.json" <<JSON
{"sources": {"a": "p/a"},
 "surface": {"source": "a", "base": $base, "subdivision": 0},
 "export": $2}
JSON
}
scene ok '{}'
scene zero '{"vdb_voxel_size": 0}'
scene many '{"vdb_voxel_size": 0.0001, "vdb_max_voxels": 1000000}'
scene surf '{"pov_surface": "nurbs"}'
scene hfdisc '{"pov_surface": "height_field"}' '{"type": "disc", "radius": 1}'

bad_case 2 "--to: unknown target 'obj' (pov, blender, vdb, exr)" -- wcast export "$T/ok.json" --to obj -o "$T/out"
bad_case 2 "--to: empty target" -- wcast export "$T/ok.json" --to pov,,exr -o "$T/out"
bad_case 2 "--to" -- wcast export "$T/ok.json" -o "$T/out"
bad_case 2 "--frames: 3-9 is outside the scene's frames 1-4" -- wcast export "$T/ok.json" --to exr -o "$T/out" --frames 3-9
bad_case 2 "--frames" -- wcast export "$T/ok.json" --to exr -o "$T/out" --frames 0-2
bad_case 1 "does not exist" -- wcast export "$T/ok.json" --to exr -o "$T/nowhere/out"
mkdir -p "$T/ro" && chmod 555 "$T/ro"
if [ "$(id -u)" = 0 ]; then
  # root writes anywhere; a file where the parent folder should be is unwritable for anyone.
  : >"$T/file"
  bad_case 1 "$T/file" -- wcast export "$T/ok.json" --to pov -o "$T/file/out"
else
  bad_case 1 "$T/ro" -- wcast export "$T/ok.json" --to pov -o "$T/ro/out"
fi
bad_case 1 "export.vdb_voxel_size" -- wcast export "$T/zero.json" --to vdb -o "$T/out"
bad_case 1 "export.vdb_voxel_size: 0.0001 gives about" -- wcast export "$T/many.json" --to vdb -o "$T/out"
bad_case 1 "vdb_max_voxels" -- wcast export "$T/many.json" --to exr,vdb -o "$T/out"
bad_case 1 "export.pov_surface: expected \"mesh2\" or \"height_field\"" -- wcast export "$T/surf.json" --to pov -o "$T/out"
bad_case 1 "export.pov_surface: \"height_field\" needs a rectangle" -- wcast export "$T/hfdisc.json" --to pov -o "$T/out"
bad_case 1 "no-such.json" -- wcast export "$T/no-such.json" --to pov -o "$T/out"
[ ! -e "$T/out" ] && [ ! -e "$T/.out.partial" ] && ok "nothing left behind" || bad "output left: $(ls -a "$T")"
chmod 755 "$T/ro"
finish
