# The set pieces in every export (issue 22 item 3, docs/export.md "The set"): scenes/demo.json
# (the smallest scene with set pieces to author: one surface and one terrain piece; its two
# recon sources take seconds, made here in a fresh cache) authored and exported to pov,
# blender and exr at once (the set's files are the run's, not a target's), frame 2. The export's set.obj, set.mtl and set_NAME.png are the bytes author
# writes (cmp); the README names them. Blender (load.py, then export_set_check.py) builds the
# set from set.obj with each piece's vertex count, the set's bounding box within float rounding
# (1e-6 of its size) and Lambertian materials of set.mtl's images. POV-Ray renders the export
# (64x36) and per region (masks from watercast's AOVs: the set, the water, the sky; the ducks
# have too few whole pixels at this size) its means agree with watercast's render (64x36,
# 64 spp) within 15% (the issue's figure for POV-Ray) + 4 standard errors of the difference
# of the means (tests/cli/export_compare.py: each image's pixel spread over the region /
# sqrt(pixels), at 64 spp about 1-3% of the set's mean; measured: set +1.3 +0.6 +0.7%, sky
# -1.2 -1.0 -1.9%). The water's region is printed and checked too, but at this size its mean
# is the sun's glint in a few pixels and its 4 SE allowance twice the mean, so the set (and the
# sky) carry the claim; docs/export.md has the converged water.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool blender "Blender 3.4 (Debian)"
need_tool povray "POV-Ray 3.7"
need_tool oiiotool "openimageio-tools"
cp -r "$SOURCE_DIR/scenes" "$T/scenes"
export WATERCAST_RECON_CACHE="$T/cache" WATERCAST_SHOT_CACHE="$T/shot"
S=$T/scenes/demo.json
"$WATERCAST" --quiet author "$S" -o "$T/au" --frames 2-2 >/dev/null 2>"$T/err" &&
  ok "author demo frame 2" || { bad "author: $(cat "$T/err")"; finish; }
"$WATERCAST" --quiet export "$S" --to pov,blender,exr -o "$T/ex" --frames 2-2 >/dev/null 2>"$T/err" &&
  ok "export --to pov,blender,exr" || { bad "export: $(cat "$T/err")"; finish; }
n=0
for f in "$T/au"/set.obj "$T/au"/set.mtl "$T/au"/set_*.png; do
  cmp -s "$f" "$T/ex/$(basename "$f")" && n=$((n + 1)) || bad "$(basename "$f"): not author's"
done
[ "$n" -ge 3 ] && ok "set.obj, set.mtl and the $((n - 2)) texture(s): author's bytes" || bad "only $n set files"
grep -q '^## The set' "$T/ex/README.md" && grep -q '"set": {"file": "set.obj"' <(tr -d '\n' <"$T/ex/export.json" | sed 's/  */ /g; s/{ /{/g') &&
  ok "README.md and export.json name the set" || bad "README.md / export.json lack the set"

# Blender: the set as set.obj has it.
timeout 300 blender -b --factory-startup --python "$T/ex/load.py" --python "$SOURCE_DIR/tests/cli/export_set_check.py" \
  -- "$T/ex/set.obj" >"$T/blender.log" 2>&1
grep -q WATERCAST_SET_DONE "$T/blender.log" || { bad "blender: $(grep -v '^$' "$T/blender.log" | tail -8)"; finish; }
read -r _ _ np _ nb < <(grep '^WATERCAST_SET pieces' "$T/blender.log")
[ "$np" -ge 1 ] && [ "$np" = "$nb" ] && ok "Blender: $nb set piece(s) as objects" || bad "pieces: file $np, Blender $nb"
while read -r _ _ name _ nf _ nbv; do
  [ "$nf" = "$nbv" ] && ok "Blender: $name has set.obj's $nf vertices" || bad "$name: set.obj $nf vertices, Blender $nbv"
done < <(grep '^WATERCAST_SET piece ' "$T/blender.log")
read -r _ _ b1 b2 b3 b4 b5 b6 _ err _ rel < <(grep '^WATERCAST_SET bbox' "$T/blender.log")
awk -v r="$rel" 'BEGIN {exit !(r <= 1e-6)}' &&
  ok "Blender: the set's bounding box ($b1 $b2 $b3)-($b4 $b5 $b6) is set.obj's (error $err, $rel of its size)" ||
  bad "bounding box off by $err ($rel of its size)"
while read -r _ _ name bsdfs _ img _ mtl _ px; do
  [ "$bsdfs" = BSDF_DIFFUSE ] && [ "$img" = "$mtl" ] && [ "$px" -gt 0 ] &&
    ok "Blender: $name a Lambertian of set.mtl's $mtl" || bad "$name: $bsdfs, image $img (set.mtl: $mtl, $px px)"
done < <(grep '^WATERCAST_SET material' "$T/blender.log")

# POV-Ray against watercast, 64x36.
"$WATERCAST" --quiet render "$S" -o "$T/wc.####.exr" --frames 2-2 --resolution 64x36 --spp 64 >/dev/null 2>"$T/err" ||
  { bad "render: $(cat "$T/err")"; finish; }
oiiotool "$T/wc.0002.exr" --ch R,G,B -o "$T/demo.beauty.exr" &&
  oiiotool "$T/wc.0002.exr" --ch R=albedo.R,G=albedo.G,B=albedo.B,A=Z -o "$T/demo.aov.exr" || bad "oiiotool split"
(cd "$T/ex" && timeout 600 povray scene.ini -D +W64 +H36 +FE +O"$T/pov.exr" -GA >"$T/pov.log" 2>&1) &&
  oiiotool "$T/pov2.exr" --ch R,G,B -o "$T/demo.pov.exr" && ok "POV-Ray rendered the export (64x36)" ||
  { bad "povray: $(tail -3 "$T/pov.log")"; finish; }
compare_regions "$T" demo pov 0.15 4 objects=0.8,0.8,0.8 set
grep -q '^WATERCAST_COMPARE demo set ' "$T/demo.cmp.log" && ok "the set region was compared" || bad "no set region"
finish
