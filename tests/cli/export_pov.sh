# watercast export --to pov (docs/export.md "POV-Ray"): scene.pov, scene.ini (frame range,
# headless), one mesh2 include per frame with the authored vertex count, the duck's model
# and transforms; POV-Ray itself renders two frames headless (exit 0, two images of the
# scene's size); export.pov_surface "height_field" renders too; POV-Ray's parse times of
# both are printed; the water mattes of both and of watercast's own render coincide.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
need_tool povray "POV-Ray 3.7"
need_tool oiiotool "openimageio-tools"
make_real_scene "$T/s" 3

"$WATERCAST" --quiet export "$T/s/scene.json" --to pov -o "$T/pov" --frames 2-3 >/dev/null 2>"$T/err" &&
  ok "export --to pov" || { bad "export: $(cat "$T/err")"; finish; }
for f in scene.pov scene.ini water.0002.inc water.0003.inc pigment.0002.png objects.0003.inc object.duck.inc; do
  [ -f "$T/pov/$f" ] && ok "$f" || bad "$f missing"
done
grep -q '^Initial_Frame=2$' "$T/pov/scene.ini" && grep -q '^Final_Frame=3$' "$T/pov/scene.ini" &&
  grep -q '^Display=Off$' "$T/pov/scene.ini" && ok "scene.ini: frames 2-3, Display=Off" || bad "scene.ini: $(cat "$T/pov/scene.ini")"
# watercast's conventions (docs/export.md "POV-Ray"; the comparison tests measure the looks):
# the sun's colour its irradiance / pi (3 / pi), max_trace_level the scene's max_depth (8),
# radiosity for the sky light, antialiasing on, a README naming the render command.
grep -q 'color rgb <0.954929658551372' "$T/pov/scene.pov" && ok "sun colour 3/pi (radiometric, POV-Ray's diffuse has no 1/pi)" ||
  bad "sun colour: $(grep -A1 light_source "$T/pov/scene.pov" | head -3)"
grep -q 'max_trace_level 8$' "$T/pov/scene.pov" && grep -q 'radiosity {' "$T/pov/scene.pov" &&
  grep -q '^Antialias=On$' "$T/pov/scene.ini" && ok "max_trace_level 8, radiosity, Antialias=On" ||
  bad "global settings: $(grep -A3 global_settings "$T/pov/scene.pov")"
grep -q 'povray scene.ini -D' "$T/pov/README.md" && ok "README.md names the render command" || bad "README.md"
# The authored mesh: (2·47+1)(2·31+1) vertices, 2·4·47·31 triangles at level 1.
nv=$(awk '/vertex_vectors/ {gsub(",", "", $3); print $3; exit}' "$T/pov/water.0002.inc")
nf=$(awk '/face_indices/ {gsub(",", "", $3); print $3; exit}' "$T/pov/water.0002.inc")
[ "$nv" = $((95 * 63)) ] && [ "$nf" = $((8 * 47 * 31)) ] && ok "mesh2: $nv vertices, $nf triangles" ||
  bad "mesh2 counts $nv $nf"
for k in normal_vectors uv_vectors face_indices; do
  grep -q "$k" "$T/pov/water.0002.inc" && ok "mesh2 has $k" || bad "no $k"
done

render_pov() {  # DIR LOG: renders the ini's frames headless (-D: Debian's povray.ini shows them)
  (cd "$1" && timeout 300 povray scene.ini -D +W96 +H64 >"$2" 2>&1)
}
render_pov "$T/pov" "$T/pov.log"
rc=$?
[ "$rc" = 0 ] && ok "povray rendered (exit 0)" || bad "povray exit $rc: $(tail -5 "$T/pov.log")"
n=$(ls "$T/pov" | grep -c '^render_[0-9]*\.png$')
[ "$n" = 2 ] && ok "two frames rendered" || bad "$n frames rendered: $(ls "$T/pov")"
f=$(ls "$T/pov" | grep '^render_.*\.png$' | head -1)
oiiotool --info "$T/pov/$f" 2>/dev/null | grep -q "96 x   64" && ok "$f is 96 x 64" || bad "$f: $(oiiotool --info "$T/pov/$f" 2>&1)"
mesh_parse=$(grep -m1 "Parse Time" "$T/pov.log")
echo "POV-Ray mesh2 (frame 2, $nf triangles): $mesh_parse"

# A plain height field over a rectangle: POV-Ray's height_field from a 16-bit PNG.
sed 's/"exr_resolution": \[64, 40\]/"exr_resolution": [64, 40], "pov_surface": "height_field"/' "$T/s/scene.json" >"$T/s/hf.json"
"$WATERCAST" --quiet export "$T/s/hf.json" --to pov -o "$T/hf" --frames 2-3 >/dev/null 2>"$T/err" &&
  ok "export pov_surface height_field" || bad "height_field export: $(cat "$T/err")"
oiiotool --info "$T/hf/water.0002.png" 2>/dev/null | grep -q "95 x   63, 1 channel, uint16" &&
  ok "water.0002.png: 16-bit grey, one pixel a vertex" || bad "height PNG: $(oiiotool --info "$T/hf/water.0002.png" 2>&1)"
grep -q "height_field" "$T/hf/water.0002.inc" && ok "the include is a height_field" || bad "no height_field"
render_pov "$T/hf" "$T/hf.log" && [ "$(ls "$T/hf" | grep -c '^render_[0-9]*\.png$')" = 2 ] &&
  ok "povray rendered the height field" || bad "height field render: $(tail -5 "$T/hf.log")"
echo "POV-Ray height_field (frame 2): $(grep -m1 "Parse Time" "$T/hf.log")"

# The two surfaces are the same water: their mattes (Declare=Mask=1, +UA: alpha 1 on the
# water only) cover the same pixels, and the pixels where watercast's own render of the scene
# (--style normals, no ground: Z < 1e9 where a ray hits) sees the water or the duck on it
# (0.9: its 1-spp jittered edge pixels differ from POV-Ray's pixel centres).
binary_mask() {  # IN CH OUT: 1 where alpha CH=A of IN > 0.5 (CH=Z: where Z < 1e9), else 0
  # (oiiotool has no threshold: the scaled difference clamped to [0, 1] is 0 or 1)
  case $2 in
    A) oiiotool "$1" --ch A --subc 0.5 --mulc 1e6 --clamp:min=0:max=1 -o "$3" >/dev/null 2>&1 ;;
    Z) oiiotool "$1" --ch Z --mulc -1 --addc 1e9 --clamp:min=0:max=1 -o "$3" >/dev/null 2>&1 ;;
  esac
}
mask_overlap() {  # A.png B.png (binary masks): "intersection/union union": 0 0 on an error
  local i u
  i=$(oiiotool "$1" "$2" --mul --printstats 2>&1 | awk '/Stats Avg/ {print $3; exit}')
  u=$(oiiotool "$1" "$2" --max --printstats 2>&1 | awk '/Stats Avg/ {print $3; exit}')
  awk -v i="$i" -v u="$u" 'BEGIN {printf "%.3f %.3f", (u + 0 > 0 ? i / u : 0), u + 0}'
}
check_overlap() {  # WHAT A.png B.png MIN: overlap >= MIN on masks covering 2%..90% of the image
  local r
  r=$(mask_overlap "$2" "$3")
  awk -v r="$r" -v m="$4" 'BEGIN {split(r, a, " "); exit !(a[1] >= m && a[2] > 0.02 && a[2] < 0.9)}' &&
    ok "$1 cover the same pixels (overlap, coverage: $r)" || bad "$1: overlap, coverage $r"
}
for d in pov hf; do
  (cd "$T/$d" && timeout 300 povray scene.ini -D +W96 +H64 +UA +SF2 +EF2 +Omask Declare=Mask=1 >/dev/null 2>&1)
  binary_mask "$T/$d/mask2.png" A "$T/$d/m.png" || bad "no mask from $T/$d/mask2.png"
done
check_overlap "mesh2 and height_field" "$T/pov/m.png" "$T/hf/m.png" 0.95
"$WATERCAST" --quiet render "$T/s/scene.json" -o "$T/n.####.exr" --frames 2-2 --style normals --spp 1 \
  >/dev/null 2>"$T/err" && binary_mask "$T/n.0002.exr" Z "$T/n.png" || bad "watercast render: $(cat "$T/err")"
check_overlap "POV-Ray's mesh2 and watercast's render" "$T/pov/m.png" "$T/n.png" 0.9
no_leftovers "$T"
finish
