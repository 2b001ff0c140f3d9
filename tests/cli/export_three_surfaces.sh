# A scene of three surfaces with a set exports to blender and pov at once and renders in both
# (tests/export_compare/three_surfaces.json: two rectangles and a disc with the floating duck,
# two reeds in the set, one with its own material colour): Blender builds the three water
# objects and the set with Lambertian materials (the first reed's reed.mtl colours, the
# second's its material's),
# Cycles renders it (load.py --output .exr), and per region (water, ground, objects: the duck
# and the reeds) its means agree with watercast's within 5% + 4 standard errors (64 spp each,
# tests/cli/export_compare.py); POV-Ray renders it too (exit 0, the scene's size) with every
# surface and set item in scene.pov.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool blender "Blender 3.4 (Debian)"
need_tool povray "POV-Ray 3.7"
need_tool oiiotool "openimageio-tools"
compare_setup "$T/c"
d=$T/c
"$WATERCAST" --quiet export "$d/three_surfaces.json" --to blender,pov -o "$d/ex" --frames 2-2 >/dev/null 2>"$d/err" &&
  ok "export --to blender,pov of three surfaces and a set" || { bad "export: $(cat "$d/err")"; finish; }
cat >"$d/check.py" <<'PY'
import bpy
names = [o.name for o in bpy.data.objects]
print("WATERCAST_SURFACES", all(n in names for n in ("left", "middle", "right")))
for k in (0, 1):
    root = bpy.data.objects["Set%d" % k]
    mats = {s.material for c in root.children for s in c.material_slots}
    kinds = sorted({n.type for m in mats for n in m.node_tree.nodes if n.type.startswith("BSDF")})
    cols = sorted({tuple(round(x, 3) for x in n.inputs["Color"].default_value[:3]) for m in mats
                   for n in m.node_tree.nodes if n.type == "BSDF_DIFFUSE"})
    print("WATERCAST_SET", k, len(root.children), ",".join(kinds), cols)
PY
timeout 300 blender -b --factory-startup --python "$d/ex/load.py" --python "$d/check.py" >"$d/check.log" 2>&1
grep -q '^WATERCAST_SURFACES True' "$d/check.log" && ok "Blender: water objects left, middle, right" || bad "surfaces: $(tail -3 "$d/check.log")"
grep -q '^WATERCAST_SET 0 [1-9][0-9]* BSDF_DIFFUSE \[(0.16, 0.26, 0.06), (0.22, 0.11, 0.04)\]' "$d/check.log" &&
  grep -q '^WATERCAST_SET 1 [1-9][0-9]* BSDF_DIFFUSE \[(0.2, 0.6, 0.1)\]' "$d/check.log" &&
  ok "Blender: the set's reeds Lambertian, reed.mtl's stalk and head colours and the item's own 0.2 0.6 0.1" ||
  bad "set: $(grep WATERCAST_SET "$d/check.log")"
# Cycles against watercast (render_other's export is the blender target alone, same scene).
watercast_reference "$d" three_surfaces && render_other "$d" three_surfaces blender &&
  compare_regions "$d" three_surfaces blender 0.05 4
(cd "$d/ex" && timeout 300 povray scene.ini -D +O"$d/pov.png" >"$d/pov.log" 2>&1) && [ -s "$d/pov2.png" ] &&
  oiiotool --info "$d/pov2.png" | grep -q "96 x   60" && ok "POV-Ray rendered the three surfaces and the set (96 x 60)" ||
  bad "povray: $(tail -3 "$d/pov.log")"
for f in water.left water.middle water.right set.0 set.1; do
  grep -q "$f" "$d/ex/scene.pov" && ok "scene.pov draws $f" || bad "scene.pov lacks $f"
done
finish
