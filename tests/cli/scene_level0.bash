# scene_level0 FILE: rewrites the scene file with every surface at subdivision 0, as the scene
# tests (tests/cli/scene_lib.bash) and their references (scripts/refresh-render-refs) render it.
scene_level0() {
  python3 - "$1" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for s in j.get("surfaces", [j.get("surface")]):
    s["subdivision"] = 0
json.dump(j, open(sys.argv[1], "w"), indent=1)
PY
}
# scene_ref_render SCENE OUT_PATTERN: frame 1 at 64x36, 2 spp (the scene tests' frame).
scene_ref_render() {
  "$WATERCAST" render "$1" -o "$2" --frames 1 --resolution 64x36 --spp 2
}
