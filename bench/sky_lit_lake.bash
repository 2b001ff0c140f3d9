# sky_lit_lake DIR: tests/cli/render_lib.bash's lake scene in DIR (DIR/scene.json) under the sky
# alone (no lights, the default sky colours), max_depth 8: the sky-lit lake of
# docs/rendering.md's sampler, adaptive and time-to-quality figures. Needs WATERCAST and
# SOURCE_DIR, and render_lib.bash sourced.
sky_lit_lake() {
  render_scene "$1" >/dev/null
  python3 - "$1/scene.json" <<'PY'
import json, sys
p = sys.argv[1]
s = json.load(open(p))
s["lights"] = []
s["render"]["max_depth"] = 8
json.dump(s, open(p, "w"))
PY
}
