# Set pieces (docs/scenes.md "Set pieces"): a scene with a river on a strip and a disc pond,
# a terrain following both and a basin round the pond, on the bundled lake footage (a 48x32
# corner, 2 frames). `author` writes set.obj, set.mtl and one texture a piece beside the
# frames and names them in author.json; `render` draws them (64x36); a bad set entry is one
# error line naming its key, with nothing written.
. "$(dirname "$0")/lib.bash"
"$WATERCAST" --quiet recon "$SOURCE_DIR/scenes/footage/lake_ripples_100x100.mp4" -o "$T/lake.patch" \
  --roi 10,10,48,32 --frames 1-2 --method basic 2>"$T/err" || { bad "recon: $(cat "$T/err")"; finish; }
scene() {
  cat >"$T/$1" <<JSON
{
  "sources": {"lake": "lake.patch"},
  "surfaces": [
    {"name": "river", "source": "lake", "height_scale": 0.05, "subdivision": 0,
     "base": {"type": "strip", "width": 0.8, "path": [[-2, -0.6], [0, 0.1], [2, -0.5]]}},
    {"name": "pond", "source": "lake", "height_scale": 0.05, "subdivision": 0,
     "base": {"type": "disc", "radius": 0.5}, "position": [0.2, 1.2, 0.1]}
  ],
  "set": [
    {"type": "terrain", "surfaces": ["river", {"name": "pond", "inset": -0.2}],
     "margin": 1, "resolution": 8$2},
    {"type": "basin", "surface": "pond", "height": 0.25, "thickness": 0.15}
  ],
  "camera": {"position": [0, -4, 3], "look_at": [0, 0.3, 0], "fov": 50},
  "render": {"resolution": [64, 36], "spp": 2, "max_depth": 3}
}
JSON
}
scene s.json ""
if "$WATERCAST" --quiet author "$T/s.json" -o "$T/a" 2>"$T/err"; then
  for f in set.obj set.mtl set_terrain1.png set_basin1.png; do
    [ -s "$T/a/$f" ] && ok "author wrote $f" || bad "author did not write $f"
  done
  grep -q '"set"' "$T/a/author.json" && ok "author.json names the set" || bad "author.json has no set"
  [ "$(grep -c '^o ' "$T/a/set.obj")" = 2 ] && ok "set.obj has two objects" || bad "set.obj objects: $(grep '^o ' "$T/a/set.obj")"
else
  bad "author: $(cat "$T/err")"
fi
if "$WATERCAST" --quiet render "$T/s.json" -o "$T/r.####.png" --frames 1 2>"$T/err" && [ -s "$T/r.0001.png" ]; then
  ok "render drew the scene with its set pieces"
else
  bad "render: $(cat "$T/err")"
fi
scene bad.json ', "bank_hieght": 1'
expect_error 1 "set[0].bank_hieght: unknown key" -- "$WATERCAST" --quiet author "$T/bad.json" -o "$T/b"
expect_error 1 "set[0].bank_hieght: unknown key" -- "$WATERCAST" --quiet render "$T/bad.json" -o "$T/b.####.png" --frames 1
finish
