# The disc's pole rendered (issue 12, docs/authoring.md "A disc's centre"): the bundled lake
# footage reconstructed (a 60x60 corner, 2 frames), cut as a disc (`circular` at radius 29,
# W = 200 segments as scenes/fountain.json has, and the prime 181) and, as the control without
# a pole, laid on a rectangle at the same scale; seen from straight above in the `normals`
# style (the shading normal itself, no lighting to hide a pattern), 128x128, subdivision 0
# and 1. A fan of slivers round the centre shows as a starburst: streaks along the radii, so
# round the centre the image changes far faster across the radii than along them. Measured
# within 0.25 R of the centre: the anisotropy, the energy of the image's differences along
# circles (1 px either side) over that along the radii, for the disc and for the rectangle
# (the water's own); asserted: disc <= 1.2 x rectangle. Printed as well: the angular variance
# (the image's variance round each circle) within 0.25 R over that at 0.4-0.6 R.
# With every ring keeping all W columns (the starburst) the anisotropy is 1.5-2.4x the
# water's; the images are kept in $BUILD_DIR/disc_pole_render.
. "$(dirname "$0")/lib.bash"
need_tool oiiotool "openimageio-tools: the image's pixels are read with it"
need_tool python3 "python3: the figures are computed with it"
"$WATERCAST" --quiet recon "$SOURCE_DIR/scenes/footage/lake_ripples_100x100.mp4" -o "$T/lake.patch" \
  --roi 20,20,60,60 --frames 1-2 --method basic 2>"$T/err" || { bad "recon: $(cat "$T/err")"; finish; }
keep="${BUILD_DIR:-$T}/disc_pole_render"
mkdir -p "$keep"
# figures IMAGE: "anisotropy-within-0.25R angular-variance-ratio"
figures() {
  oiiotool --dumpdata "$1" 2>&1 | python3 -c '
import math, sys
px, w, h = {}, 0, 0
for line in sys.stdin:  # "Pixel (x, y): r g b (r g b normalised)"
    line = line.strip()
    if not line.startswith("Pixel ("): continue
    xy, vals = line[7:].split("):")
    x, y = (int(v) for v in xy.split(","))
    px[(x, y)] = [float(v) / 255 for v in vals.split("(")[0].split()]
    w, h = max(w, x + 1), max(h, y + 1)
def at(x, y):  # bilinear
    x0, y0 = int(math.floor(x)), int(math.floor(y))
    a, b = x - x0, y - y0
    out = [0.0, 0.0, 0.0]
    for dx, dy, wt in ((0, 0, (1-a)*(1-b)), (1, 0, a*(1-b)), (0, 1, (1-a)*b), (1, 1, a*b)):
        p = px[(x0 + dx, y0 + dy)]
        for c in range(3): out[c] += wt * p[c]
    return out
# Radius 1 seen from 3 above with a 40 degree vertical field of view, in pixels.
R = 1.0 / (3 * math.tan(math.radians(20))) * h / 2
cx, cy = w / 2 - 0.5, h / 2 - 0.5
def d2(a, b): return sum((a[k] - b[k]) ** 2 for k in range(3))
def zone(f0, f1):  # (anisotropy, mean angular variance) over circles 1 px apart
    et = er = var = 0.0
    rings = 0
    rho = f0 * R
    while rho <= f1 * R:
        n = max(16, int(round(2 * math.pi * rho)))
        s = []
        for i in range(n):
            c, sn = math.cos(2 * math.pi * i / n), math.sin(2 * math.pi * i / n)
            x, y = cx + rho * c, cy + rho * sn
            s.append(at(x, y))
            et += d2(at(x - sn, y + c), at(x + sn, y - c))
            er += d2(at(x + c, y + sn), at(x - c, y - sn))
        for k in range(3):
            m = sum(v[k] for v in s) / n
            var += sum((v[k] - m) ** 2 for v in s) / n
        rings += 1
        rho += 1.0
    return et / er, var / rings
a_in, v_in = zone(0.05, 0.25)
a_mid, v_mid = zone(0.4, 0.6)
print("%.3f %.3f" % (a_in, v_in / v_mid))
'
}
scene() {  # SOURCE BASE LEVEL
  cat <<JSON
{
  "sources": {"lake": "lake.patch",
              "disc": {"op": "circular", "input": "lake", "centre": [29.5, 29.5], "radius": 29,
                       "segments": ${4:-200}}},
  "surface": {"source": "$1", "base": $2, "height_scale": 0.15, "subdivision": $3},
  "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40},
  "lights": [{"type": "sun", "direction": [0, 0, -1], "intensity": 3}],
  "environment": {"ground": false},
  "render": {"resolution": [128, 128], "spp": 4, "style": "normals"}
}
JSON
}
for level in 0 1; do
  # The control: the same water on a rectangle, 1/29 a pixel (the disc's radius is 29 pixels).
  scene lake '{"type": "rectangle", "pixel_size": 0.0344827586}' $level >"$T/rect.json"
  rect="$keep/rectangle_level$level.png"
  "$WATERCAST" --quiet render "$T/rect.json" -o "$rect" --frames 1 2>"$T/err" ||
    { bad "render the rectangle, level $level: $(cat "$T/err")"; continue; }
  read -r a_rect _ <<<"$(figures "$rect")"
  for segments in 200 181; do
    scene disc '{"type": "disc", "radius": 1.0}' $level $segments >"$T/disc.json"
    img="$keep/disc_W${segments}_level$level.png"
    "$WATERCAST" --quiet render "$T/disc.json" -o "$img" --frames 1 2>"$T/err" ||
      { bad "render W=$segments level $level: $(cat "$T/err")"; continue; }
    read -r a_disc var_ratio <<<"$(figures "$img")"
    what="W=$segments level $level: anisotropy within 0.25 R $a_disc, the water's own (rectangle) $a_rect; angular variance within 0.25 R over 0.4-0.6 R $var_ratio ($img)"
    python3 -c "import sys; sys.exit(0 if $a_disc <= 1.2 * $a_rect else 1)" && ok "$what" || bad "$what"
  done
done
finish
