# Several surfaces a scene (docs/scenes.md "Several surfaces") through the program: `author`
# writes surface.NAME.####.ply and foam.NAME.####.exr for each and lists them in author.json;
# a malformed `surfaces` is one error line (exit 1) and no output; `render` (in process and
# --from the authored folder) and POV-Ray rendering `export --to pov` both show the water
# over both footprints (left and right) and not over the gap between them.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"

need_tool oiiotool "openimageio-tools"
need_tool povray "POV-Ray 3.7"
make_patch "$T/p/a" 16 12 3 10 1 && make_patch "$T/p/b" 12 12 3 10 2 || { bad "make_patch"; finish; }
# Two 2 x 2 squares at x = -1.5 and x = +1.5, seen straight down over 6 x 3 units.
cat >"$T/scene.json" <<'JSON'
{
  "sources": {"a": "p/a", "b": "p/b"},
  "surfaces": [
    {"name": "left", "source": "a", "base": {"type": "rectangle", "size": [2, 2]},
     "position": [-1.5, 0, 0], "height_scale": 0.02, "subdivision": 0},
    {"name": "right", "source": "b", "base": {"type": "rectangle", "size": [2, 2]},
     "position": [1.5, 0, -0.5], "height_scale": 0.02, "subdivision": 1}
  ],
  "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 41.1},
  "environment": {"ground": false},
  "render": {"resolution": [48, 24], "spp": 1}
}
JSON

"$WATERCAST" --quiet author "$T/scene.json" -o "$T/out" 2>"$T/err" && ok "author ran" ||
  { bad "author: $(cat "$T/err")"; finish; }
for f in surface.left.0001.ply surface.right.0003.ply foam.left.0002.exr foam.right.0002.exr; do
  [ -f "$T/out/$f" ] && ok "$f" || bad "$f missing: $(ls "$T/out")"
done
[ ! -e "$T/out/surface.0001.ply" ] && ok "no unnamed surface.0001.ply" || bad "surface.0001.ply written"
nv=$(ply_vertices "$T/out/surface.right.0002.ply")
[ "$nv" = $((23 * 23)) ] && ok "right: level 1 of 12 x 12, $nv vertices" || bad "right: $nv vertices"
grep -q '"surface.right.####.ply"' "$T/out/author.json" && ok "author.json lists surface.right.####.ply" ||
  bad "author.json: $(cat "$T/out/author.json")"

sed 's/"name": "right"/"name": "left"/' "$T/scene.json" >"$T/dup.json"
expect_error 1 "dup.json: surfaces[1].name: 'left' is used twice" -- "$WATERCAST" author "$T/dup.json" -o "$T/dup"
sed 's/"name": "right"/"name": "r\/1"/' "$T/scene.json" >"$T/slash.json"
expect_error 1 "surfaces[1].name: 'r/1' is not a surface name" -- "$WATERCAST" author "$T/slash.json" -o "$T/slash"

# mean COLUMNS IMAGE: the mean of the first channel over the pixel columns X0-X1 (all rows).
mean() { oiiotool "$2" --ch 0 --cut "$1" --printstats 2>&1 | awk '/Stats Avg/ {print $3; exit}'; }
# covers WHAT MASK: the mask (1 on water) is ~1 over both squares' middles, 0 over the gap.
covers() {
  local l r g
  l=$(mean 6x12+8+6 "$2") r=$(mean 6x10+32+7 "$2") g=$(mean 2x24+23+0 "$2")
  awk -v l="$l" -v r="$r" -v g="$g" 'BEGIN {exit !(l > 0.99 && r > 0.99 && g < 0.01)}' &&
    ok "$1: water on the left ($l) and right ($r), none in the gap ($g)" ||
    bad "$1: left $l, right $r, gap $g"
}
z_mask() {  # EXR OUT: 1 where a camera ray hit (Z < 1e9)
  oiiotool "$1" --ch Z --mulc -1 --addc 1e9 --clamp:min=0:max=1 -o "$2" >/dev/null 2>&1
}
"$WATERCAST" --quiet render "$T/scene.json" -o "$T/n.####.exr" --frames 2 --style normals 2>"$T/err" &&
  z_mask "$T/n.0002.exr" "$T/n.png" && covers "render" "$T/n.png" || bad "render: $(cat "$T/err")"
"$WATERCAST" --quiet render "$T/scene.json" --from "$T/out" -o "$T/f.####.exr" --frames 2 --style normals \
  2>"$T/err" && z_mask "$T/f.0002.exr" "$T/f.png" && covers "render --from" "$T/f.png" ||
  bad "render --from: $(cat "$T/err")"

"$WATERCAST" --quiet export "$T/scene.json" --to pov -o "$T/pov" --frames 2-3 2>"$T/err" && ok "export --to pov" ||
  { bad "export: $(cat "$T/err")"; finish; }
for f in water.left.0002.inc water.right.0002.inc pigment.left.0002.png pigment.right.0002.png; do
  [ -f "$T/pov/$f" ] && ok "pov: $f" || bad "pov: $f missing"
done
(cd "$T/pov" && timeout 300 povray scene.ini -D +W48 +H24 +UA +SF2 +EF2 +Omask Declare=Mask=1 >"$T/pov.log" 2>&1) &&
  oiiotool "$T/pov/mask2.png" --ch A -o "$T/pm.png" >/dev/null 2>&1 && covers "POV-Ray" "$T/pm.png" ||
  bad "povray: $(tail -3 "$T/pov.log")"
finish
