# sun_lit_lake DIR MODE: the sun-lit shallow lake of issue 24 in DIR/MODE.json (MODE the
# render.caustics mode: off, path or manifold): tests/cli/render_lib.bash's real lake patch
# stretched over 5 x 5 units, a sand bed 0.3 below the rest level, a sun of intensity 3 and
# 0.53 degrees, the default sky, a low camera, photoreal, max_depth 8 (docs/rendering.md
# "Caustics" and "Time to quality"). DIR/scene.json is render_lib's scene (made if missing).
# Needs WATERCAST and SOURCE_DIR, and render_lib.bash sourced.
sun_lit_lake() {
  [ -f "$1/scene.json" ] || render_scene "$1" >/dev/null
  python3 - "$1/scene.json" "$1/$2.json" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for k in ("objects", "set"):
    s.pop(k, None)
s["surface"]["base"] = {"type": "rectangle", "size": [5, 5]}
s["camera"] = {"position": [0, -3.4, 0.8], "look_at": [0, 0, -0.25], "fov": 50}
s["lights"] = [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3, "angle": 0.53}]
s["environment"] = {"ground_depth": 0.3, "ground_color": [0.76, 0.66, 0.48]}
s["render"] = {"max_depth": 8, "caustics": sys.argv[3]}
json.dump(s, open(sys.argv[2], "w"))
PY
}
