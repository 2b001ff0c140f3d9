# watercast export --to blender (docs/export.md "Blender"): `blender -b --python DIR/load.py`
# builds the scene; the water's vertex count and the frame range are the export's; changing
# frames moves the vertices (the Mesh Cache modifier's, from water.pc2) to the positions
# `watercast author` writes for that frame (its PLY, to float precision), with no velocity
# attribute (load.py loads it only as a render with motion blur on starts: then it equals the
# PLY's velocities, and it is gone after the render); Cycles renders a frame headless at 4
# spp; with motion blur on the frame differs from the sharp one, and a pair of renders of the
# water as an emitting checker of its UVs (32 spp, no shading noise) shows the blur along the
# flow: the blurred checker is the sharp one averaged over some pixels along x (the flow's
# direction on screen) within less than 0.9x the error of any average along y and of none
# (measured: 0.050 over 3 px, against 0.067 for none and for the best across). The old measure (the shaded 4-spp frames'
# mean gradients along x and y) was noise-bound: both rose with the blur. The scene saves as
# a .blend.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
need_tool blender "Blender 3.4 (Debian)"
need_tool oiiotool "openimageio-tools"
make_real_scene "$T/s" 3
# A fast flow (6 px a frame along x) so that the motion blur is several pixels long.
sed -i 's/"global_flow": \[0.5, 0\]/"global_flow": [6, 0]/' "$T/s/scene.json"

"$WATERCAST" --quiet export "$T/s/scene.json" --to blender -o "$T/bl" >/dev/null 2>"$T/err" &&
  ok "export --to blender" || { bad "export: $(cat "$T/err")"; finish; }
for f in load.py watercast_look.py README.md blender.json topology.bin water.pc2 water.0001.bin water.0003.bin foam.0002.png; do
  [ -f "$T/bl/$f" ] && ok "$f" || bad "$f missing"
done
"$WATERCAST" --quiet author "$T/s/scene.json" -o "$T/au" >/dev/null 2>"$T/err" || bad "author: $(cat "$T/err")"

timeout 600 blender -b --factory-startup --python "$T/bl/load.py" --python "$SOURCE_DIR/tests/cli/export_blender_check.py" \
  -- "$T/au" 2,3,1 "$T/img" >"$T/blender.log" 2>&1
grep -q WATERCAST_DONE "$T/blender.log" && ok "Blender loaded, changed frames, rendered" ||
  { bad "blender: $(grep -v '^$' "$T/blender.log" | tail -15)"; finish; }
got=$(awk '/^WATERCAST_VERTICES/ {print $2, $4, $5}' "$T/blender.log")
[ "$got" = "$((95 * 63)) 1 3" ] && ok "Blender: water of $((95 * 63)) vertices, frames 1-3" || bad "Blender reports '$got'"
# check_frames LOG WHAT VELOCITY_ERROR_TEST: the frames' position errors, movement and velocity.
check_frames() {
  while read -r _ f _ pe _ ve _ mv _ s; do
    awk -v p="$pe" -v v="$ve" "BEGIN {exit !(p <= 1e-6 && $3)}" &&
      ok "$2 frame $f: vertices at the authored positions (max error $pe), velocity ($ve), frame change $s s" ||
      bad "$2 frame $f: position error $pe, velocity error $ve"
    [ "$f" = 2 ] || awk -v m="$mv" 'BEGIN {exit !(m > 1e-3)}' && true || bad "$2 frame $f: vertices did not move ($mv)"
  done < <(grep '^WATERCAST_FRAME' "$1")
}
check_frames "$T/blender.log" "" "v == -1"
read -r _ _ vs _ vb _ after < <(grep '^WATERCAST_RENDER_VELOCITY' "$T/blender.log")
awk -v s="$vs" -v b="$vb" 'BEGIN {exit !(s == -1 && b >= 0 && b <= 1e-5)}' && [ "$after" = False ] &&
  ok "velocity attribute only for the blurred render, the PLY's (max error $vb), removed after it" ||
  bad "velocity attribute at the sharp render $vs, at the blurred $vb, left after: $after"
for k in sharp blur mask; do
  oiiotool --info "$T/img_$k.png" 2>/dev/null | grep -q "96 x   64" && ok "Cycles rendered img_$k.png" || bad "no render $k"
done
read -r _ _ diff _ < <(grep '^WATERCAST_BLUR' "$T/blender.log")
awk -v d="$diff" 'BEGIN {exit !(d > 0.002)}' && ok "motion blur changes the frame (mean |difference| $diff)" ||
  bad "motion blur: mean difference $diff"
read -r _ _ px _ ex lx _ ey ly _ e1 < <(grep '^WATERCAST_BLUR_FIT' "$T/blender.log")
awk -v ex="$ex" -v ey="$ey" -v e1="$e1" -v lx="$lx" 'BEGIN {exit !(lx > 1 && ex < 0.9 * ey && ex < 0.9 * e1)}' &&
  ok "the blurred frame is the sharp one smeared along the flow over $lx px (mean error $ex on $px water pixels; across it at best $ey over $ly px, unsmeared $e1)" ||
  bad "blur fit over $px px: along the flow $ex ($lx px), across $ey ($ly px), unsmeared $e1"

# The look (export_blender_look_check.py): the duck's head where blender.json's pose puts it,
# absorption exp(-a) through 1 unit, dielectric water, Lambertian ground and duck, caustics
# off passing shadow rays, the render settings; and with an HDRI (made here) and a ground,
# the world's environment texture, strength and rotation.
look() {  # DIR WHAT
  timeout 300 blender -b --factory-startup --python "$1/load.py" --python "$SOURCE_DIR/tests/cli/export_blender_look_check.py" \
    -- "$1" 2 >"$T/look.log" 2>&1
  while read -r _ r name detail; do
    [ "$r" = ok ] && ok "$2 $name: $detail" || bad "$2 $name: $detail"
  done < <(grep '^WATERCAST_LOOK ' "$T/look.log")
  grep -q '^WATERCAST_LOOK_DONE' "$T/look.log" || bad "$2 look check: $(tail -5 "$T/look.log")"
}
look "$T/bl" "Blender"
oiiotool --pattern constant:color=0.5,0.6,0.7 16x8 3 -o "$T/s/sky.exr" >/dev/null 2>&1
sed 's/"environment": {"ground": false}/"environment": {"ground": true, "hdri": "sky.exr", "hdri_strength": 2, "hdri_rotation": 30}/' \
  "$T/s/scene.json" >"$T/s/hdri.json"
"$WATERCAST" --quiet export "$T/s/hdri.json" --to blender -o "$T/hb" >/dev/null 2>"$T/err" || bad "hdri export: $(cat "$T/err")"
look "$T/hb" "Blender (HDRI)"
grep -q "blender -b --python load.py" "$T/bl/README.md" && grep -q "topology.bin" "$T/bl/README.md" &&
  ok "README.md names the files and the render command" || bad "README.md: $(head -5 "$T/bl/README.md")"

# load.py's options after --: --output's extension picks the format (.exr linear float RGBA,
# .png 8-bit), --frames renders that range, --resolution and --samples are honoured; a bad
# value is one line and exit status 2, nothing rendered.
timeout 300 blender -b --factory-startup --python "$T/bl/load.py" -- --frames 2-3 --resolution 32x20 --samples 2 \
  --output "$T/out/f.####.exr" >"$T/opt.log" 2>&1
for f in 2 3; do
  info=$(oiiotool --info -v "$T/out/f.000$f.exr" 2>/dev/null)
  echo "$info" | grep -q "32 x   20, 4 channel, float" && echo "$info" | grep -q 'channel list: R, G, B, A' &&
    ok "--output f.####.exr frame $f: 32x20 float R G B A" || bad "--output exr frame $f: $(echo "$info" | head -3)"
done
[ ! -e "$T/out/f.0001.exr" ] && ok "--frames 2-3 renders no frame 1" || bad "--frames 2-3 rendered frame 1"
timeout 300 blender -b --factory-startup --python "$T/bl/load.py" -- --render-frame 3 --resolution 32x20 --samples 2 \
  --output "$T/out/still.png" >"$T/opt.log" 2>&1
oiiotool --info "$T/out/still.png" 2>/dev/null | grep -q "32 x   20, 4 channel, uint8 png" &&
  ok "--render-frame 3 --output still.png: 8-bit RGBA PNG" || bad "--output png: $(ls "$T/out") $(tail -3 "$T/opt.log")"
for a in "--frames 7-9" "--resolution 0x5" "--samples 0" "--output $T/out/bad.tif"; do
  o=(--output "$T/out/bad.png")
  [ "${a#--output}" = "$a" ] || o=()
  # shellcheck disable=SC2086
  timeout 120 blender -b --factory-startup --python "$T/bl/load.py" -- $a "${o[@]}" >"$T/bad.log" 2>&1
  rc=$?
  line=$(grep -c '^load.py: error: ' "$T/bad.log")
  [ "$rc" = 2 ] && [ "$line" = 1 ] && [ ! -e "$T/out/bad.png" ] && [ ! -e "$T/out/bad.tif" ] && ok "load.py $a: $(grep '^load.py: error' "$T/bad.log")" ||
    bad "load.py $a: exit $rc, $(tail -2 "$T/bad.log")"
done

# An unknown option is left to a later script (not an error, not taken for --samples): the
# build goes on and --output renders at the scene's own samples.
timeout 300 blender -b --factory-startup --python "$T/bl/load.py" -- --samples 1 --resolution 16x10 --sample 1000000 \
  --render-frame 2 --output "$T/out/unknown.png" >"$T/unk.log" 2>&1
[ -s "$T/out/unknown.png" ] && ! grep -q '^load.py: error' "$T/unk.log" &&
  ok "an unknown option (--sample) is left to later scripts" || bad "unknown option: $(tail -3 "$T/unk.log")"

# Saved as a .blend.
timeout 300 blender -b --factory-startup --python "$T/bl/load.py" -- --save "$T/scene.blend" >"$T/save.log" 2>&1
[ -s "$T/scene.blend" ] && ok "saved as scene.blend" || bad "save: $(tail -5 "$T/save.log")"
no_leftovers "$T"
finish
