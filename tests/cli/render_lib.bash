# Helpers for the render CLI tests (source after lib.bash): a real water patch reconstructed
# from the bundled footage (scenes/footage, a 48x32 corner of the lake clip, 4 frames) and a
# tiny scene around it with the duck floating and a reed from the set.
# render_scene DIR: writes DIR/lake.patch and DIR/scene.json (64x36, 4 spp).
render_scene() {
  local d=$1
  mkdir -p "$d"
  "$WATERCAST" --quiet recon "$SOURCE_DIR/scenes/footage/lake_ripples_100x100.mp4" -o "$d/lake.patch" \
    --roi 10,10,48,32 --frames 1-4 --method basic 2>"$d/recon.err" ||
    { echo "FAIL: recon of the footage: $(cat "$d/recon.err")"; return 1; }
  cp "$SOURCE_DIR"/scenes/models/{duck,reed}.{obj,mtl} "$d/"
  cat >"$d/scene.json" <<'JSON'
{
  "sources": {"lake": "lake.patch"},
  "surface": {"source": "lake", "base": {"type": "rectangle", "pixel_size": 0.05},
              "height_scale": 0.15, "subdivision": 1},
  "objects": [{"name": "duck", "type": "floating", "model": "duck.obj", "start": [20, 16],
               "scale": 2.0, "heading": "flow"}],
  "set": [{"model": "reed.obj", "position": [0.9, 0.5, -0.2], "scale": 0.8,
           "material": {"color": [0.3, 0.5, 0.2]}}],
  "camera": {"position": [0, -2.6, 1.5], "look_at": [0, 0, 0], "fov": 45},
  "lights": [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3}],
  "environment": {"ground_depth": 0.4},
  "render": {"resolution": [64, 36], "spp": 4, "max_depth": 4}
}
JSON
}
