# Helpers for the comparison tests (tests/cli/export_compare_*.sh, docs/export.md
# "Comparison"); source after lib.bash.
# compare_setup DIR: the comparison scenes (tests/export_compare) in DIR with what they read:
# flow.patch (watercast recon of the bundled flowing-water clip, 48x32, frames 1-3),
# duck.obj, reed.obj, sky.exr (a 64x32 HDRI: warm towards u = 0, cool towards u = 1, brighter
# up) and scenes/ (the example scenes' footage, HDRIs and models, which demo.json and
# fountain.json read; their recon sources go to a cache in DIR).
compare_setup() {
  local d=$1
  mkdir -p "$d"
  cp "$SOURCE_DIR"/tests/export_compare/*.json "$d/"
  cp -r "$SOURCE_DIR/scenes" "$d/scenes"
  export WATERCAST_RECON_CACHE="$d/cache" WATERCAST_SHOT_CACHE="$d/shot"
  cp "$SOURCE_DIR"/scenes/models/{duck,reed}.{obj,mtl} "$d/"
  "$WATERCAST" --quiet recon "$SOURCE_DIR/scenes/footage/flowing_water_100x100.mp4" -o "$d/flow.patch" \
    --roi 20,30,48,32 --frames 1-3 >/dev/null 2>"$d/recon.err" || { bad "recon: $(cat "$d/recon.err")"; finish; }
  oiiotool --pattern fill:topleft=1.6,1.2,0.8:topright=0.6,0.9,1.6:bottomleft=0.5,0.4,0.3:bottomright=0.3,0.35,0.5 64x32 3 \
    -o "$d/sky.exr" >/dev/null 2>&1 || bad "oiiotool: cannot make sky.exr"
}

# watercast_reference DIR SCENE [SPP]: watercast's render of frame 2 at the scene's size,
# split into SCENE.beauty.exr (R G B) and SCENE.aov.exr (albedo as R G B, Z as A).
watercast_reference() {
  local d=$1 s=$2 spp=${3:-}
  local extra=()
  [ -n "$spp" ] && extra=(--spp "$spp")
  "$WATERCAST" --quiet render "$d/$s.json" -o "$d/$s.wc.####.exr" --frames 2-2 "${extra[@]}" >/dev/null 2>"$d/$s.err" ||
    { bad "$s: watercast render: $(cat "$d/$s.err")"; return 1; }
  oiiotool "$d/$s.wc.0002.exr" --ch R,G,B -o "$d/$s.beauty.exr" &&
    oiiotool "$d/$s.wc.0002.exr" --ch R=albedo.R,G=albedo.G,B=albedo.B,A=Z -o "$d/$s.aov.exr" ||
    { bad "$s: oiiotool cannot split the render"; return 1; }
}

# render_other DIR SCENE TARGET [SPP]: exports frame 2 to TARGET (blender or pov) and renders
# it at the scene's size into DIR/SCENE.TARGET.exr (linear): blender -b with load.py's
# --output, POV-Ray headless (-D) to OpenEXR.
render_other() {
  local d=$1 s=$2 t=$3 spp=${4:-}
  "$WATERCAST" --quiet export "$d/$s.json" --to "$t" -o "$d/$s.$t" --frames 2-2 >/dev/null 2>"$d/$s.err" ||
    { bad "$s: export --to $t: $(cat "$d/$s.err")"; return 1; }
  case $t in
    blender)
      local extra=()
      [ -n "$spp" ] && extra=(--samples "$spp")
      timeout 600 blender -b --factory-startup --python "$d/$s.$t/load.py" -- --render-frame 2 "${extra[@]}" \
        --output "$d/$s.$t.exr" >"$d/$s.$t.log" 2>&1 ;;
    pov)
      (cd "$d/$s.$t" && timeout 600 povray scene.ini -D +FE +O"$d/$s.$t.exr" -GA >"$d/$s.$t.log" 2>&1) &&
        mv "$d/$s.$t"2.exr "$d/$s.$t.exr" ;;
  esac
  [ -s "$d/$s.$t.exr" ] || { bad "$s: $t rendered nothing: $(tail -3 "$d/$s.$t.log")"; return 1; }
}

# compare_regions DIR SCENE TARGET TOL K [EXPECT...]: export_compare.py's region means of
# TARGET's render against watercast's (allowed: TOL x watercast's mean + K standard errors;
# EXPECT region=value,tolerance for both), one ok/FAIL line per region.
compare_regions() {
  local d=$1 s=$2 t=$3 tol=$4 k=$5
  shift 5
  timeout 300 blender -b --factory-startup --python "$SOURCE_DIR/tests/cli/export_compare.py" -- \
    "$d/$s.beauty.exr" "$d/$s.aov.exr" "$d/$s.$t.exr" "$s:0.35,0.3,0.22" "$tol" "$k" "$@" >"$d/$s.cmp.log" 2>&1
  local n=0
  while read -r _ _ region _ px _ w1 w2 w3 _ o1 o2 o3 _ r1 r2 r3 _ a1 a2 a3 verdict; do
    n=$((n + 1))
    local msg="$t $s $region ($px px): watercast $w1 $w2 $w3, $t $o1 $o2 $o3 (relative $r1 $r2 $r3; allowed $a1 $a2 $a3)"
    [ "$verdict" = ok ] && ok "$msg" || bad "$msg"
  done < <(grep '^WATERCAST_COMPARE ' "$d/$s.cmp.log")
  [ "$n" -gt 0 ] && grep -q '^WATERCAST_COMPARE_RESULT' "$d/$s.cmp.log" || bad "$t $s: no comparison: $(tail -5 "$d/$s.cmp.log")"
}
