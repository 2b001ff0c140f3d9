# render.caustics "manifold" exports as "path" (docs/export.md "Blender"): a scene with it
# exports to blender and pov; its POV-Ray files are those of the same scene with "path" (cmp),
# blender.json keeps "manifold", and in Blender the water is plain glass as with "path" (no
# Light Path "Is Shadow Ray" mix, the suns visible to transmission rays, the sky sampled as a
# light), where "off" has the mix. watercast renders the same scene in manifold mode (its
# solver line printed).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool blender "Blender 3.4 (Debian)"
compare_setup "$T/c"
d=$T/c
for mode in manifold path off; do
  sed "s/\"shutter\": 0}/\"shutter\": 0, \"caustics\": \"$mode\"}/" "$d/lake.json" >"$d/lake_$mode.json"
  grep -q "\"caustics\": \"$mode\"" "$d/lake_$mode.json" || bad "lake_$mode.json: not made"
  "$WATERCAST" --quiet export "$d/lake_$mode.json" --to blender,pov -o "$d/$mode" --frames 2-2 >/dev/null 2>"$d/err" &&
    ok "caustics $mode: export --to blender,pov" || bad "caustics $mode: export: $(cat "$d/err")"
done
n=0
for f in "$d/path"/*.pov "$d/path"/*.inc "$d/path"/*.png; do
  cmp -s "$f" "$d/manifold/$(basename "$f")" && n=$((n + 1)) || bad "$(basename "$f"): manifold's differs from path's"
done
[ "$n" -ge 4 ] && ok "POV-Ray: manifold's $n files are path's" || bad "only $n POV-Ray files compared"
grep -q '"caustics": "manifold"' "$d/manifold/blender.json" && ok "blender.json keeps caustics manifold" ||
  bad "blender.json: $(grep caustics "$d/manifold/blender.json")"
cat >"$d/check.py" <<'PY'
import bpy
water = bpy.data.materials["Water"]
kinds = {n.type for n in water.node_tree.nodes}
suns = [o for o in bpy.data.objects if o.type == "LIGHT" and o.data.type == "SUN"]
print("WATERCAST_LOOK", "LIGHT_PATH" in kinds, all(o.visible_transmission for o in suns),
      bpy.context.scene.world.cycles.sampling_method, flush=True)
PY
for mode in manifold path off; do
  timeout 300 blender -b --factory-startup --python "$d/$mode/load.py" --python "$d/check.py" >"$d/$mode.log" 2>&1
  read -r _ lp vt ws < <(grep '^WATERCAST_LOOK' "$d/$mode.log")
  case $mode in
    off) [ "$lp $vt $ws" = "True False NONE" ] && ok "off: the Is Shadow Ray mix, suns unseen by transmission rays, no sky sampling" ||
      bad "off: '$lp $vt $ws' $(tail -3 "$d/$mode.log")" ;;
    *) [ "$lp $vt" = "False True" ] && [ "$ws" != NONE ] && ok "$mode: plain glass (no shadow-ray mix, suns and sky as lights: $ws)" ||
      bad "$mode: '$lp $vt $ws' $(tail -3 "$d/$mode.log")" ;;
  esac
done
if "$WATERCAST" render "$d/lake_manifold.json" -o "$d/r.####.png" --frames 2-2 --resolution 32x18 \
  --spp 2 >"$d/r.out" 2>"$d/r.err" && [ -s "$d/r.0002.png" ]; then
  ok "watercast renders it in manifold mode: $(grep -i -m1 manifold "$d/r.err" "$d/r.out" | cut -c1-160)"
else
  bad "watercast render in manifold mode: $(grep error "$d/r.err" | head -2)"
fi
finish
