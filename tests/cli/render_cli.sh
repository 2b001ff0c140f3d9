# watercast render (docs/rendering.md, ../shared/docs/interfaces.md "Rendered images"): a tiny scene
# from a real patch rendered end to end: PNG and EXR per frame, the EXR's channels (oiiotool),
# --threads 1 and 2 byte-identical (photoreal's Sobol sampler and the independent one), kill -9 then --resume giving the files of an uninterrupted
# render, --resume re-rendering when the settings change, --from an author folder giving the
# same pixels (idiff), the styles.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/render_lib.bash"

need_tool oiiotool "openimageio-tools: the EXR channels are read with it"
need_tool idiff "openimageio-tools: images are compared with it"
"$WATERCAST" render --help | grep -q -- "--resolution" && ok "render --help" || bad "render --help"
render_scene "$T/s" || finish
S="$T/s/scene.json"

# PNG frames, quiet, with one and two threads: identical bytes.
mkdir -p "$T/a" "$T/b"
"$WATERCAST" --threads 1 --quiet render "$S" -o "$T/a/img.####.png" --frames 1-3 >"$T/out" 2>"$T/err" &&
  ok "render 3 frames" || { bad "render: $(cat "$T/err")"; finish; }
[ ! -s "$T/err" ] && [ ! -s "$T/out" ] && ok "--quiet prints nothing" || bad "--quiet printed: $(cat "$T/err" "$T/out")"
"$WATERCAST" --threads 2 render "$S" -o "$T/b/img.####.png" --frames 1-3 >"$T/out" 2>"$T/err" ||
  bad "render --threads 2: $(cat "$T/err")"
[ "$(grep -c '^frame [0-9]*: .* s, 4 spp, .* Mrays/s' "$T/out")" = 3 ] && ok "one summary line a frame" ||
  bad "summary lines: $(cat "$T/out")"
for t in 0001 0002 0003; do
  cmp -s "$T/a/img.$t.png" "$T/b/img.$t.png" && ok "frame $t: --threads 1 = --threads 2" ||
    bad "frame $t differs between --threads 1 and 2"
done
oiiotool --info "$T/a/img.0002.png" | grep -q "64 x  *36, 3 channel, uint8 png" && ok "PNG is 64x36 8-bit RGB" ||
  bad "PNG: $(oiiotool --info "$T/a/img.0002.png")"
cmp -s "$T/a/img.0001.png" "$T/a/img.0002.png" && bad "frames 1 and 2 are identical (nothing moves?)" ||
  ok "frames differ"
# render.sampler "independent" (the PCG streams): its own image, also thread-count independent.
sed 's/"max_depth": 4}/"max_depth": 4, "sampler": "independent"}/' "$S" >"$T/s/pcg.json"
"$WATERCAST" --threads 1 --quiet render "$T/s/pcg.json" -o "$T/a/pcg.####.png" --frames 2 2>"$T/err" &&
  "$WATERCAST" --threads 2 --quiet render "$T/s/pcg.json" -o "$T/b/pcg.####.png" --frames 2 2>>"$T/err" ||
  bad "render.sampler independent: $(cat "$T/err")"
cmp -s "$T/a/pcg.0002.png" "$T/b/pcg.0002.png" && ok "independent sampler: --threads 1 = --threads 2" ||
  bad "independent sampler: --threads 1 and 2 differ"
cmp -s "$T/a/pcg.0002.png" "$T/a/img.0002.png" && bad "render.sampler independent changes nothing" ||
  ok "render.sampler independent: another image than Sobol"

# EXR: beauty and AOV layers (Nuke's naming), float by default, half with render.exr_half.
"$WATERCAST" --quiet render "$S" -o "$T/e.####.exr" --frames 2 --spp 2 2>"$T/err" || bad "EXR: $(cat "$T/err")"
info=$(oiiotool --info -v "$T/e.0002.exr")
for c in R G B A Z N.X N.Y N.Z albedo.R albedo.G albedo.B foam motion.X motion.Y; do
  echo "$info" | grep -q "channel list:.*\b$c\b" || bad "EXR lacks channel $c"
done
echo "$info" | grep -q "channel list: R, G, B, A, Z" && ok "EXR channels: $(echo "$info" | grep 'channel list')" ||
  bad "EXR channel list: $(echo "$info" | grep 'channel list')"
echo "$info" | grep -q "float" && echo "$info" | grep -q 'watercast:settings: "[0-9a-f]\{16\}"' &&
  ok "EXR is float and carries the settings hash" || bad "EXR header: $info"
sed 's/"max_depth": 4}/"max_depth": 4, "exr_half": true}/' "$S" >"$T/s/half.json"
"$WATERCAST" --quiet render "$T/s/half.json" -o "$T/h.exr" --frames 2 --spp 2 2>"$T/err" &&
  oiiotool --info "$T/h.exr" | grep -q "half" && ok "render.exr_half writes half" || bad "exr_half: $(cat "$T/err")"
# render.transparent_background: the PNG gets straight alpha, the EXR's A is coverage (without
# the ground the camera sees the environment around the lake patch: those pixels 0, the
# patch's 1).
sed -e 's/"max_depth": 4}/"max_depth": 4, "transparent_background": true}/' \
  -e 's/"ground_depth": 0.4}/"ground": false}/' "$S" >"$T/s/clear.json"
"$WATERCAST" --quiet render "$T/s/clear.json" -o "$T/c.####.png" --frames 2 --spp 2 2>"$T/err" &&
  oiiotool --info "$T/c.0002.png" | grep -q "64 x  *36, 4 channel, uint8 png" &&
  ok "render.transparent_background: RGBA PNG" || bad "transparent PNG: $(cat "$T/err") $(oiiotool --info "$T/c.0002.png")"
"$WATERCAST" --quiet render "$T/s/clear.json" -o "$T/c.####.exr" --frames 2 --spp 2 2>"$T/err" ||
  bad "transparent EXR: $(cat "$T/err")"
a_range=$(oiiotool "$T/c.0002.exr" --ch A --printstats 2>&1 | grep -iE "stats (min|max)")
echo "$a_range" | grep -Eq "Stats Min: 0(\.0+)? " && echo "$a_range" | grep -Eq "Max: 1(\.0+)? " &&
  ok "transparent EXR: A from 0 (sky) to 1 (covered)" || bad "transparent EXR alpha: $a_range"

# kill -9 in the middle of a 4-frame render, then --resume: the files of an uninterrupted run.
args=(--frames 1-4 --spp 24 --resolution 96x54)
mkdir -p "$T/u" "$T/k"
"$WATERCAST" --quiet render "$S" -o "$T/u/f.####.exr" "${args[@]}" 2>"$T/err" || bad "uninterrupted: $(cat "$T/err")"
"$WATERCAST" --quiet render "$S" -o "$T/k/f.####.exr" "${args[@]}" 2>/dev/null &
pid=$!
for _ in $(seq 1 600); do [ -e "$T/k/f.0002.exr" ] && break; sleep 0.05; done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
done_before=$(ls "$T/k" | grep -c '^f\.')
"$WATERCAST" render "$S" -o "$T/k/f.####.exr" "${args[@]}" --resume >"$T/out" 2>"$T/err" ||
  bad "--resume: $(cat "$T/err")"
skipped=$(grep -c "^frame .*skipped" "$T/out")
[ "$skipped" -ge 1 ] && [ "$skipped" -le 3 ] && ok "--resume skipped $skipped complete frame(s) ($done_before there after the kill)" ||
  bad "--resume skipped $skipped frames: $(cat "$T/out")"
grep -qx "resume: kept frames .* (.* rendered anew)" "$T/out" && ok "--resume: $(grep '^resume:' "$T/out")" ||
  bad "no resume line: $(cat "$T/out")"
for t in 0001 0002 0003 0004; do
  cmp -s "$T/u/f.$t.exr" "$T/k/f.$t.exr" && ok "frame $t after kill + resume = uninterrupted" ||
    bad "frame $t differs after kill + resume"
done
no_leftovers "$T/k"
"$WATERCAST" render "$S" -o "$T/k/f.####.exr" --frames 1-4 --spp 25 --resolution 96x54 --resume >"$T/out" 2>"$T/err"
[ "$(grep -c "^frame .*skipped" "$T/out")" = 0 ] && ok "--resume re-renders frames of other settings" ||
  bad "--resume kept frames of other settings: $(cat "$T/out")"

# --from an author folder: the same meshes, so the same pixels.
"$WATERCAST" --quiet author "$S" -o "$T/auth" --frames 1-4 2>"$T/err" || bad "author: $(cat "$T/err")"
"$WATERCAST" --quiet render "$S" -o "$T/from.####.exr" --frames 3 --from "$T/auth" 2>"$T/err" ||
  bad "--from: $(cat "$T/err")"
"$WATERCAST" --quiet render "$S" -o "$T/inproc.####.exr" --frames 3 2>"$T/err"
idiff -fail 0 -failpercent 0 "$T/from.0003.exr" "$T/inproc.0003.exr" >"$T/idiff" 2>&1 &&
  ok "--from DIR gives the pixels of in-process authoring" || bad "--from differs: $(tail -3 "$T/idiff")"

# Styles.
for s in clay normals; do
  "$WATERCAST" --quiet render "$S" -o "$T/$s.png" --frames 1 --style "$s" 2>"$T/err" && [ -s "$T/$s.png" ] &&
    ok "--style $s" || bad "--style $s: $(cat "$T/err")"
done
no_leftovers "$T"
finish
