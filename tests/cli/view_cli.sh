# watercast view (../shared/docs/interfaces.md, docs/recon_sfs.md): a contact sheet PNG of one patch
# frame; bad input gives one error line, the right exit status and no file.
. "$(dirname "$0")/lib.bash"
need_tool oiiotool "openimageio-tools: the test patch is written with it"
mkdir "$T/out"

# A 16x12, 3-frame patch made with oiiotool: heights and sfs ramps along x, velocity (2,-1)
# at the right edge, foam 1 everywhere; an input image for frame 1 only.
P="$T/patch"
mkdir "$P"
for t in 1 2 3; do
  oiiotool --pattern fill:left=0,0,0,0,1:right=1,0.5,2,-1,1 16x12 5 \
    --chnames height,sfs,vel.u,vel.v,foam -d float -d foam=half -o "$P/frame.000$t.exr" ||
    bad "oiiotool could not write a frame"
done
oiiotool --pattern checker:width=4:height=4 16x12 1 -d uint8 -o "$P/input.0001.png" ||
  bad "oiiotool could not write the input"
cat >"$P/patch.json" <<'JSON'
{"format": "watercast-patch", "version": 1, "width": 16, "height": 12, "frames": 3, "fps": 25,
 "source": {}, "method": "basic", "parameters": {},
 "metrics": {"ed_per_frame": [0, 0.01, 0.03], "seconds": 1,
             "ed_per_frame_by_method": {"horn-schunck": [0, 0.02, 0.05]}}}
JSON

# Sheet size (docs/recon_sfs.md): scale ceil(200/16) = 13, panels 208x156, margins 8, label
# bands 20, plot 240: (8 + 5*(208+8)) x (8+20+156+8+240+8) = 1088 x 440.
for f in 1 2 3; do
  if "$WATERCAST" --quiet view "$P" -o "$T/out/sheet$f.png" --frame $f 2>"$T/err"; then
    ok "view --frame $f"
  else
    bad "view --frame $f: $(cat "$T/err")"
  fi
done
"$WATERCAST" --quiet view "$P" -o "$T/out/default.png" || bad "view with the default frame"
cmp -s "$T/out/default.png" "$T/out/sheet1.png" && ok "default frame is 1" || bad "default is not frame 1"
info=$(oiiotool --info "$T/out/sheet2.png" 2>&1)
echo "$info" | grep -q "1088 x  *440, 3 channel, uint8 png" && ok "sheet 1088x440 RGB" || bad "sheet: $info"
# The foam panel (panel 4 at x = 8 + 4*216 = 872, y = 28) is white: foam = 1 everywhere.
stats=$(oiiotool "$T/out/sheet2.png" --cut 208x156+872+28 --printstats 2>&1)
echo "$stats" | grep -q "Stats Min: 1.000000 1.000000 1.000000" && ok "foam panel white" ||
  bad "foam panel: $stats"
# Frame 1 shows its stored input (a checker) in panel 0, frame 2 the SFS ramp instead.
s1=$(oiiotool "$T/out/sheet1.png" --cut 208x156+8+28 --printstats 2>&1 | grep "Stats StdDev")
s2=$(oiiotool "$T/out/sheet2.png" --cut 208x156+8+28 --printstats 2>&1 | grep "Stats StdDev")
[ "$s1" != "$s2" ] && ok "input panel differs with and without input.0001.png" || bad "input panel"
"$WATERCAST" view --help | grep -q -- "--frame" && ok "view --help" || bad "view --help"
rm -f "$T/out/"*

# Errors: one line, exit 2 for flags, 1 for files; nothing left in $T/out.
expect_error 2 "--frame" -- "$WATERCAST" view "$P" -o "$T/out/s.png" --frame 0
expect_error 2 "--frame" -- "$WATERCAST" view "$P" -o "$T/out/s.png" --frame 4
expect_error 2 "--frame" -- "$WATERCAST" view "$P" -o "$T/out/s.png" --frame -1
expect_error 2 "--frame" -- "$WATERCAST" view "$P" -o "$T/out/s.png" --frame two
expect_error 2 "--output" -- "$WATERCAST" view "$P"
expect_error 2 "s.jpg" -- "$WATERCAST" view "$P" -o "$T/out/s.jpg"
expect_error 1 "no-such-patch" -- "$WATERCAST" view "$T/no-such-patch" -o "$T/out/s.png"
mkdir "$T/empty"
expect_error 1 "patch.json" -- "$WATERCAST" view "$T/empty" -o "$T/out/s.png"
expect_error 1 "no-dir" -- "$WATERCAST" view "$P" -o "$T/out/no-dir/s.png"
cp -r "$P" "$T/broken"
head -c 100 "$P/frame.0002.exr" >"$T/broken/frame.0002.exr"
expect_error 1 "frame.0002.exr" -- "$WATERCAST" view "$T/broken" -o "$T/out/s.png" --frame 2
printf '\x89PNG\r\n\x1a\n' >"$T/broken/input.0001.png"
expect_error 1 "input.0001.png" -- "$WATERCAST" view "$T/broken" -o "$T/out/s.png" --frame 1
oiiotool --pattern constant:color=0.5 20x12 1 -d uint8 -o "$T/broken/input.0003.png"
expect_error 1 "input.0003.png" -- "$WATERCAST" view "$T/broken" -o "$T/out/s.png" --frame 3
cp -r "$P" "$T/badjson"
sed 's/"horn-schunck": \[0, 0.02, 0.05\]/"horn-schunck": [0, "x"]/' "$P/patch.json" >"$T/badjson/patch.json"
expect_error 1 "ed_per_frame_by_method.horn-schunck[1]" -- "$WATERCAST" view "$T/badjson" -o "$T/out/s.png"
n=$(find "$T/out" -mindepth 1 | wc -l)
[ "$n" -eq 0 ] && ok "no output left behind" || { bad "left behind:"; find "$T/out"; }

# On a real reconstruction: a short lake clip (a failed recon is a failure, not a skip).
need_data "$SHARED_DATA/video/lake_ripples_100x100.mp4"
if "$WATERCAST" --quiet recon "$SHARED_DATA/video/lake_ripples_100x100.mp4" -o "$T/lake" \
  --frames 1-3 --method basic 2>"$T/err"; then
  "$WATERCAST" --quiet view "$T/lake" -o "$T/out/lake.png" --frame 2 &&
    oiiotool --info "$T/out/lake.png" | grep -q "1048 x" && ok "view of a recon patch" ||
    bad "view of a recon patch"
else
  bad "recon of the lake clip failed: $(head -1 "$T/err")"
fi
finish
