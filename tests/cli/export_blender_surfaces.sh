# watercast export --to blender of a scene with several surfaces (docs/export.md "Blender"):
# scenes/water_slide.json (a strip descending into a pool, and here a duck floating on the
# pool) at subdivision 0 on a patch `watercast recon` makes from the bundled footage, 3
# frames, motion blur on. The export has each surface's files under its name
# (topology.NAME.bin, water.NAME.####.bin, water.NAME.pc2, foam.NAME.####.png) and none of
# the one-surface names; `blender -b` with its load.py builds one water object per surface,
# named after it, whose evaluated vertices at frames 3 and 2 equal `watercast author`'s
# surface.NAME.####.ply (to 1e-5) with no velocity attribute; as a Cycles render (motion blur
# on) starts, each has its velocity attribute equal to its PLY's velocities, gone after the
# render; the render (192x128, 4 spp, film transparent, the duck hidden) is opaque where either
# surface projects and transparent away from both; the duck is keyframed at every frame; the
# scene saved as a .blend and opened again puts both surfaces at the PLY's vertices.
# Resume per surface: the export of 8 frames at subdivision 2 killed with kill -9 mid-way and
# resumed gives files identical to an uninterrupted one (both point caches included).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
. "$(dirname "$0")/resume_lib.bash"
need_tool blender "Blender 3.4 (Debian)"

mkdir -p "$T/s/models"
"$WATERCAST" --quiet recon "$SOURCE_DIR/scenes/footage/flowing_water_100x100.mp4" -o "$T/s/flow.patch" \
  --roi 20,30,48,32 --frames 1-8 >/dev/null 2>"$T/err" || { bad "recon: $(cat "$T/err")"; finish; }
cp "$SOURCE_DIR"/scenes/models/duck.{obj,mtl} "$T/s/models/"
# water_slide.json with both surfaces on the reconstructed patch (its own sources reconstruct
# the longer clips), a duck on the pool, subdivision 0, no ground (so only the water can be
# opaque), a tiny render with motion blur.
python3 - "$SOURCE_DIR/scenes/water_slide.json" "$T/s/scene.json" <<'PY' || { bad "scene"; finish; }
import json, sys
j = json.load(open(sys.argv[1]))
j["sources"] = {"slide": "flow.patch", "pool": "flow.patch"}
for s in j["surfaces"]:
    s["subdivision"] = 0
    s["source"] = s["name"]
j["objects"] = [{"name": "duck", "type": "floating", "surface": "pool", "model": "models/duck.obj",
                 "start_world": [4.6, 0.3], "scale": 0.25, "heading": "flow"}]
j["environment"] = {"ground": False}
j["render"] = {"resolution": [96, 64], "spp": 4, "shutter": 0.5}
json.dump(j, open(sys.argv[2], "w"), indent=1)
PY

"$WATERCAST" --quiet export "$T/s/scene.json" --to blender -o "$T/bl" --frames 1-3 >/dev/null 2>"$T/err" &&
  ok "export --to blender of two surfaces" || { bad "export: $(cat "$T/err")"; finish; }
for n in slide pool; do
  for f in topology.$n.bin water.$n.pc2 water.$n.0001.bin water.$n.0003.bin foam.$n.0002.png; do
    [ -f "$T/bl/$f" ] && ok "$f" || bad "$f missing"
  done
done
for f in topology.bin water.pc2 water.0001.bin foam.0001.png; do
  [ ! -e "$T/bl/$f" ] && ok "no one-surface $f" || bad "$f written"
done
"$WATERCAST" --quiet author "$T/s/scene.json" -o "$T/au" --frames 1-3 >/dev/null 2>"$T/err" || bad "author: $(cat "$T/err")"

timeout 600 blender -b --factory-startup --python "$T/bl/load.py" \
  --python "$SOURCE_DIR/tests/cli/export_blender_surfaces_check.py" -- "$T/au" slide,pool 3,2 "$T/img.png" "$T/scene.blend" \
  >"$T/blender.log" 2>&1
grep -q WATERCAST_DONE "$T/blender.log" && ok "Blender loaded, changed frames, rendered" ||
  { bad "blender: $(grep -v '^$' "$T/blender.log" | tail -15)"; finish; }
for n in slide pool; do
  nv=$(ply_vertices "$T/au/surface.$n.0002.ply")
  got=$(awk -v n="$n" '$1 == "WATERCAST_OBJECT" && $2 == n {print $3}' "$T/blender.log")
  [ -n "$nv" ] && [ "$got" = "$nv" ] && ok "Blender: object '$n' of $nv vertices" || bad "object '$n': '$got' vertices, PLY $nv"
done
read -r _ _ _ nc _ kf < <(grep '^WATERCAST_MODEL' "$T/blender.log")
[ "${nc:-0}" -ge 1 ] && [ "$kf" = 1,2,3 ] && ok "duck: $nc imported mesh(es) under its root, keyframed at frames $kf" ||
  bad "duck: children ${nc:-none}, keyframes ${kf:-none}"
while read -r _ f n _ pe _ vel _ s; do
  awk -v p="$pe" 'BEGIN {exit !(p <= 1e-5)}' && [ "$vel" = False ] &&
    ok "frame $f, $n: vertices at author's surface.$n.$(printf %04d "$f").ply (max error $pe), no velocity attribute, frame change $s s" ||
    bad "frame $f, $n: position error $pe, velocity attribute $vel"
done < <(grep '^WATERCAST_FRAME' "$T/blender.log")
[ "$(grep -c '^WATERCAST_FRAME' "$T/blender.log")" = 4 ] || bad "expected 4 frame lines"
while read -r _ n _ ve _ after _ px _ a; do
  awk -v v="$ve" 'BEGIN {exit !(v >= 0 && v <= 1e-5)}' && [ "$after" = False ] &&
    ok "$n: velocity attribute at the blurred render, the PLY's (max error $ve), removed after it" ||
    bad "$n: velocity attribute at the render $ve, left after: $after"
  awk -v p="$px" -v a="$a" 'BEGIN {exit !(p >= 20 && a >= 0.95)}' &&
    ok "$n in the render: mean alpha $a over the $px pixels inside its footprint" ||
    bad "$n in the render: mean alpha $a over $px pixels"
done < <(grep '^WATERCAST_RENDER' "$T/blender.log")
[ "$(grep -c '^WATERCAST_RENDER' "$T/blender.log")" = 2 ] || bad "expected 2 render lines"
read -r _ _ px _ a < <(grep '^WATERCAST_BACKGROUND' "$T/blender.log")
awk -v p="$px" -v a="$a" 'BEGIN {exit !(p >= 2000 && a <= 0.02)}' &&
  ok "background: mean alpha $a over the $px pixels away from both surfaces" || bad "background: alpha $a over $px pixels"

# The saved .blend, opened with its scripts allowed (-y: the handler's text block registers
# load.py's handlers): both surfaces' modifiers move their vertices to frame 2's PLY.
timeout 300 blender -b -y "$T/scene.blend" --python-expr '
import bpy, numpy as np, sys
bpy.context.scene.frame_set(2)
dg = bpy.context.evaluated_depsgraph_get()
handlers = [f.__name__ for f in bpy.app.handlers.render_pre]
for name in ("slide", "pool"):
    ev = bpy.data.objects[name].evaluated_get(dg).data
    co = np.empty(3 * len(ev.vertices), dtype=np.float32)
    ev.vertices.foreach_get("co", co)
    d = open(sys.argv[-1] + "/surface.%s.0002.ply" % name, "rb").read()
    e = d.index(b"end_header\n") + 11
    ply = np.frombuffer(d[e : e + 48 * len(ev.vertices)], dtype="<f4").reshape(-1, 12)[:, 0:3]
    print("WATERCAST_SAVED", name, float(np.abs(co.reshape(-1, 3) - ply).max()), "watercast_render_pre" in handlers)
' -- "$T/au" >"$T/saved.log" 2>&1
[ "$(awk '/^WATERCAST_SAVED/ && $3 <= 1e-5 && $4 == "True"' "$T/saved.log" | wc -l)" = 2 ] &&
  ok "scene.blend: both surfaces at frame 2's PLY, render_pre handler registered ($(grep -c '^WATERCAST_SAVED' "$T/saved.log") surfaces)" ||
  bad "scene.blend: $(grep '^WATERCAST_SAVED' "$T/saved.log"; tail -5 "$T/saved.log")"

# Resume per surface: the 8 frames at subdivision 2 (2 x 23,009 vertices, so that a frame takes
# long enough to be caught between two), killed with kill -9 mid-way (maybe between the two
# surfaces' files of a frame), leave no output folder and only complete files; --resume gives
# every file (each surface's point cache and per-frame files, blender.json) cmp-identical to an
# uninterrupted export.
sed 's/"subdivision": 0/"subdivision": 2/' "$T/s/scene.json" >"$T/s/scene2.json"
run_export() { "$WATERCAST" --quiet export "$T/s/scene2.json" --to blender -o "$@"; }
every_file() { (cd "$1" && find . -type f | sort); }
run_export "$T/ref" >/dev/null 2>"$T/err" || { bad "reference export: $(cat "$T/err")"; finish; }
if kill_midway "$T/out" 16 'water.*.*.bin' -- "$WATERCAST" --quiet export "$T/s/scene2.json" --to blender -o "$T/out"; then
  p=$(partial "$T/out")
  incomplete=0
  while read -r f; do
    case "$(basename "$f")" in
      .*) ;;
      *) cmp -s "$T/ref/$f" "$p/$f" || { bad "$f in the partial folder is not complete"; incomplete=$((incomplete + 1)); } ;;
    esac
  done < <(every_file "$p")
  [ ! -e "$T/out" ] && [ "$incomplete" = 0 ] &&
    ok "killed with $KILLED_AT of 16 surface frame files written: no $T/out, only complete files" ||
    bad "after the kill: $T/out exists or $incomplete incomplete files"
  run_export "$T/out" --resume >/dev/null 2>"$T/err" || bad "--resume: $(cat "$T/err")"
  diffs=0
  while read -r f; do cmp -s "$T/ref/$f" "$T/out/$f" || { bad "$f differs after --resume"; diffs=$((diffs + 1)); }; done < <(every_file "$T/ref")
  [ "$(every_file "$T/ref")" = "$(every_file "$T/out")" ] && [ "$diffs" = 0 ] &&
    ok "resumed export identical to the uninterrupted one ($(every_file "$T/ref" | wc -l) files, cmp; water.slide.pc2, water.pool.pc2 among them)" ||
    bad "resumed export differs: $(diff <(every_file "$T/ref") <(every_file "$T/out") | head -5 | tr '\n' ' ')"
else
  bad "could not kill the export mid-way"
fi
no_leftovers "$T"
finish
