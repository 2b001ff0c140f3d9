# watercast render --adaptive and render.adaptive (docs/rendering.md "Adaptive sampling"): on
# the real lake patch, --threads 1 and 2 give byte-identical EXRs with adaptive sampling on; the
# EXR gets a `samples` layer (counts from min_spp to spp, not all equal); --adaptive 0 gives the
# image of no adaptive sampling at all; the scene key does what the flag does; bad values are
# one-line errors naming the flag or the key.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/render_lib.bash"

need_tool oiiotool "openimageio-tools: the EXR channels are read with it"
need_tool idiff "openimageio-tools: images are compared with it"
"$WATERCAST" render --help | grep -q -- "--adaptive" && ok "render --help lists --adaptive" ||
  bad "render --help lacks --adaptive"
render_scene "$T/s" || finish
S="$T/s/scene.json"
args=(--frames 2 --spp 64 --resolution 48x27)
"$WATERCAST" --threads 1 --quiet render "$S" -o "$T/a.####.exr" "${args[@]}" --adaptive 0.05 2>"$T/err" &&
  "$WATERCAST" --threads 2 render "$S" -o "$T/b.####.exr" "${args[@]}" --adaptive 0.05 >"$T/out" 2>>"$T/err" ||
  bad "render --adaptive: $(cat "$T/err")"
cmp -s "$T/a.0002.exr" "$T/b.0002.exr" && ok "--adaptive: --threads 1 = --threads 2" ||
  bad "--adaptive: --threads 1 and 2 differ"
grep -q "adaptive 0.05: .* spp a pixel on average" "$T/out" && ok "prints $(grep adaptive "$T/out")" ||
  bad "no adaptive summary line: $(cat "$T/out")"
stats=$(oiiotool "$T/a.0002.exr" --ch samples --printstats 2>&1 | grep -iE "stats (min|max)")
echo "$stats" | grep -Eq "Stats Min: 16(\.0+)? " && echo "$stats" | grep -Eq "Max: (3[2-9]|[4-6][0-9])(\.0+)? " &&
  ok "samples layer from 16 to more: $(echo $stats | tr -s ' ')" || bad "samples layer: $stats"
# --adaptive 0: off, the pixels of a render without the flag (the files differ only in the
# settings hash: none, the hash covers adaptive only when it is on).
"$WATERCAST" --quiet render "$S" -o "$T/off.####.exr" "${args[@]}" --adaptive 0 2>"$T/err" &&
  "$WATERCAST" --quiet render "$S" -o "$T/plain.####.exr" "${args[@]}" 2>>"$T/err" ||
  bad "render --adaptive 0: $(cat "$T/err")"
cmp -s "$T/off.0002.exr" "$T/plain.0002.exr" && ok "--adaptive 0 = no flag (same bytes)" ||
  bad "--adaptive 0 differs from no flag"
oiiotool --info -v "$T/plain.0002.exr" | grep -q "channel list:.*samples" &&
  bad "samples layer without adaptive sampling" || ok "no samples layer when off"
cmp -s "$T/a.0002.exr" "$T/plain.0002.exr" && bad "--adaptive 0.05 changed nothing" ||
  ok "--adaptive 0.05: another image"
# The scene key: the same file as the flag (min_spp 16 is the default).
sed 's/"max_depth": 4}/"max_depth": 4, "adaptive": {"threshold": 0.05, "min_spp": 16}}/' "$S" >"$T/s/ad.json"
"$WATERCAST" --threads 2 --quiet render "$T/s/ad.json" -o "$T/k.####.exr" "${args[@]}" 2>"$T/err" ||
  bad "render.adaptive: $(cat "$T/err")"
idiff -fail 0 -warn 0 "$T/k.0002.exr" "$T/a.0002.exr" >/dev/null && ok "render.adaptive = --adaptive (pixels)" ||
  bad "render.adaptive differs from --adaptive"
expect_error 2 "--adaptive" -- "$WATERCAST" render "$S" -o "$T/x.exr" --adaptive 2
expect_error 2 "--adaptive" -- "$WATERCAST" render "$S" -o "$T/x.exr" --adaptive abc
sed 's/"max_depth": 4}/"max_depth": 4, "adaptive": {"min_spp": 8}}/' "$S" >"$T/s/bad1.json"
expect_error 1 "render.adaptive" -- "$WATERCAST" render "$T/s/bad1.json" -o "$T/x.exr"
sed 's/"max_depth": 4}/"max_depth": 4, "adaptive": {"threshold": 0.01, "min_spp": 1}}/' "$S" >"$T/s/bad2.json"
expect_error 1 "render.adaptive.min_spp" -- "$WATERCAST" render "$T/s/bad2.json" -o "$T/x.exr"
finish
