# Regression images: each style of tests/cli/render_refs.bash rendered at 64x36 and compared
# with its committed reference (tests/render_refs/STYLE.png) by idiff at the table's
# thresholds; on failure the difference image is written beside the test's output
# ($BUILD_DIR/render_regression/STYLE.diff.png) and named. Refresh: scripts/refresh-render-refs.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/render_lib.bash"
. "$(dirname "$0")/render_refs.bash"
need_tool idiff "openimageio-tools: the images are compared with it"
render_scene "$T/s" || finish
refs="$SOURCE_DIR/tests/render_refs"
keep="${BUILD_DIR:-$T}/render_regression"
mkdir -p "$keep"
for line in "${REF_STYLES[@]}"; do
  read -r style fail pct <<<"$line"
  [ -f "$refs/$style.png" ] || { bad "no reference $refs/$style.png (scripts/refresh-render-refs)"; continue; }
  render_ref "$T/s/scene.json" "$style" "$T/$style.png" 2>"$T/err" || { bad "$style: $(cat "$T/err")"; continue; }
  if idiff -fail "$fail" -failpercent "$pct" "$refs/$style.png" "$T/$style.png" >"$T/idiff" 2>&1; then
    ok "$style matches its reference (fail $fail, failpercent $pct)"
  else
    idiff -o "$keep/$style.diff.png" -abs -scale 10 "$refs/$style.png" "$T/$style.png" >/dev/null 2>&1
    cp "$T/$style.png" "$keep/$style.png"
    bad "$style differs from its reference: $(grep -E 'pixels|Max error' "$T/idiff" | head -2 | tr '\n' ' ') diff: $keep/$style.diff.png"
  fi
done
finish
