# watercast export --to vdb (docs/export.md "VDB"): water.####.vdb per frame, which OpenVDB's
# vdb_print lists with the grids surface (a level set of floats), vel (vec3s) and foam
# (float), all at the scene's voxel size (0.02). The zero level against the mesh is checked
# by export/export_vdb_test.cpp (BoxSampler at every vertex).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
need_tool vdb_print "libopenvdb-tools"
make_real_scene "$T/s" 2

"$WATERCAST" --quiet export "$T/s/scene.json" --to vdb -o "$T/vdb" >/dev/null 2>"$T/err" &&
  ok "export --to vdb" || { bad "export: $(cat "$T/err")"; finish; }
[ -f "$T/vdb/water.0001.vdb" ] && [ -f "$T/vdb/water.0002.vdb" ] && ok "water.0001.vdb, water.0002.vdb" ||
  bad "files: $(ls "$T/vdb")"
vdb_print -l "$T/vdb/water.0002.vdb" >"$T/print" 2>&1 && ok "vdb_print reads it" || bad "vdb_print: $(cat "$T/print")"
cat "$T/print"
# One line per grid: name, tree type, class, vector type, voxel size.
awk '/^Name:/ {if (n) print n, t, c, v, s; n = $2; t = c = v = s = "-"}
     /Type: Tree_/ {t = $2} /^  class:/ {$1 = ""; c = substr($0, 2); gsub(" ", "_", c)}
     /vector_type:/ {$1 = ""; v = substr($0, 2); gsub(" ", "_", v)} /voxel size:/ {s = $3}
     END {if (n) print n, t, c, v, s}' "$T/print" >"$T/grids"
cat "$T/grids"
grep -qx "surface Tree_float_5_4_3 level_set - 0.02" "$T/grids" && ok "surface: float level set, voxel 0.02" || bad "surface grid"
grep -qx "vel Tree_vec3s_5_4_3 unknown contravariant_relative 0.02" "$T/grids" &&
  ok "vel: vec3s, contravariant relative, voxel 0.02" || bad "vel grid"
grep -qx "foam Tree_float_5_4_3 fog_volume - 0.02" "$T/grids" && ok "foam: float fog volume, voxel 0.02" || bad "foam grid"
no_leftovers "$T"
finish
