# Helpers for the export CLI tests (source after lib.bash and author_lib.bash).
# make_real_scene DIR [FRAMES]: a water patch reconstructed by `watercast recon` from the
# bundled flowing-water footage (a 48x32 region, FRAMES frames, default 4) and DIR/scene.json
# on a 2.4 x 1.6 rectangle with a floating duck (scenes/models/duck.obj), a camera looking
# down at it, one sun, no ground (so the water is all a render hits), a tiny render size.
make_real_scene() {
  local d=$1 n=${2:-4}
  mkdir -p "$d"
  "$WATERCAST" --quiet recon "$SOURCE_DIR/scenes/footage/flowing_water_100x100.mp4" -o "$d/flow.patch" \
    --roi 20,30,48,32 --frames "1-$n" >/dev/null 2>"$d/recon.err" || { bad "recon: $(cat "$d/recon.err")"; finish; }
  cp "$SOURCE_DIR"/scenes/models/duck.{obj,mtl} "$d/"
  # A grey duck (the model's default before its MTL colours): the checks here are of the export's
  # mechanics, and export_blender's motion-blur direction check is measured with it.
  printf 'newmtl body\nKd 0.8 0.8 0.8\nnewmtl beak\nKd 0.8 0.8 0.8\n' >"$d/duck.mtl"
  cat >"$d/scene.json" <<'JSON'
{
  "sources": {"flow": "flow.patch"},
  "surface": {"source": "flow", "base": {"type": "rectangle", "size": [2.4, 1.6]},
              "height_scale": 0.2, "subdivision": 1, "position": [0.1, 0.05, 0.0]},
  "global_flow": [0.5, 0],
  "objects": [{"name": "duck", "type": "floating", "model": "duck.obj", "start": [12, 14],
               "scale": 0.3}],
  "camera": {"position": [0.3, -3.0, 2.4], "look_at": [0, 0, 0], "fov": 40},
  "lights": [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3, "angle": 2}],
  "environment": {"ground": false},
  "render": {"resolution": [96, 64], "spp": 4, "caustics": "off"},
  "export": {"vdb_voxel_size": 0.02, "vdb_depth": 0.3, "exr_resolution": [64, 40]}
}
JSON
}
