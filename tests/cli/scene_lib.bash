# The example scenes end to end, as in a fresh clone: scenes/ copied alone into $T (footage,
# HDRIs, models and scene files: what a clone has), a fresh recon cache in $T, then author,
# render and export with no step before them. Source after lib.bash; then scene_end_to_end NAME.
need_tool oiiotool "the rendered frame's mean (0-255) is read with oiiotool --stats"
. "$(dirname "${BASH_SOURCE[0]}")/scene_level0.bash"
need_tool idiff "openimageio-tools: each scene's frame is compared with its reference"
cp -r "$SOURCE_DIR/scenes" "$T/scenes"
export WATERCAST_RECON_CACHE="$T/cache"
# Once-per-shot work (blend weights, extend seams) computed by author and loaded by the others.
export WATERCAST_SHOT_CACHE="$T/shot"

# The number of distinct recon definitions of a scene file.
recon_sources() {
  python3 - "$1" <<'PY'
import json, sys
defs = set()
def walk(j):
    if isinstance(j, dict):
        if j.get("op") == "recon":
            defs.add(json.dumps({k: v for k, v in j.items() if k != "cache"}, sort_keys=True))
            return
        for v in j.values(): walk(v)
    elif isinstance(j, list):
        for v in j: walk(v)
walk(json.load(open(sys.argv[1])))
print(len(defs))
PY
}

scene_end_to_end() {
  local name=$1 s="$T/scenes/$1.json" t0 ms n
  # Low resolution: every surface at subdivision 0 (the grid of the patches themselves); the
  # sources, and so the reconstruction and the once-per-shot work, are the scene's own.
  scene_level0 "$s"
  n=$(recon_sources "$s")
  [ "$n" -ge 1 ] || bad "$name: no recon source"
  t0=$(date +%s%N)
  if "$WATERCAST" author "$s" -o "$T/a" --frames 1-2 >"$T/out" 2>"$T/err"; then
    ms=$((($(date +%s%N) - t0) / 1000000))
    ok "$name: author frames 1-2 from a fresh clone and cache in $ms ms: $(tail -1 "$T/out")"
  else
    bad "$name: author: $(grep error "$T/err" | head -2)"
    return
  fi
  local made
  made=$(grep -c "reconstructed" "$T/err")
  [ "$made" -eq "$n" ] && ok "$name: author reconstructed its $n recon source(s)" ||
    bad "$name: author reconstructed $made of $n recon sources"
  local entries
  entries=$(find "$T/cache" -maxdepth 1 -name '*.patch' -type d | wc -l)
  [ "$entries" -eq "$n" ] && ok "$name: $n cache entries" || bad "$name: $entries cache entries, expected $n"
  ls "$T/a"/surface*.0001.ply >/dev/null 2>&1 && ok "$name: surface PLYs written" || bad "$name: no surface PLY"
  t0=$(date +%s%N)
  if scene_ref_render "$s" "$T/r.####.png" >"$T/out" 2>"$T/err"; then
    ms=$((($(date +%s%N) - t0) / 1000000))
    ok "$name: render 64x36 frame 1 in $ms ms"
  else
    bad "$name: render: $(grep error "$T/err" | head -2)"
  fi
  grep -q reconstructed "$T/err" && bad "$name: render reconstructed (the cache should have served it)"
  # Against the scene's committed reference (tests/render_refs/scenes/NAME.png, made the same
  # way by scripts/refresh-render-refs): 64x36, 2 spp, subdivision 0, the photoreal thresholds of
  # tests/cli/render_refs.bash (the render is deterministic: the same program gives the same
  # pixels; the thresholds allow the sanitizer build's last-bit differences). On failure the
  # difference image is kept ($BUILD_DIR/scene_refs/NAME.diff.png) and named.
  local ref="$SOURCE_DIR/tests/render_refs/scenes/$name.png" keep="${BUILD_DIR:-$T}/scene_refs"
  if [ ! -f "$ref" ]; then
    bad "$name: no reference $ref (scripts/refresh-render-refs)"
  elif idiff -fail 0.03 -failpercent 1.0 "$ref" "$T/r.0001.png" >"$T/idiff" 2>&1; then
    ok "$name: frame 1 matches its reference (fail 0.03, failpercent 1)"
  else
    mkdir -p "$keep"
    idiff -o "$keep/$name.diff.png" -abs -scale 10 "$ref" "$T/r.0001.png" >/dev/null 2>&1
    cp "$T/r.0001.png" "$keep/$name.png"
    bad "$name: frame 1 differs from its reference: $(grep -E 'pixels|Max error' "$T/idiff" | head -2 | tr '\n' ' ') diff: $keep/$name.diff.png"
  fi
  local mean
  mean=$(oiiotool --stats "$T/r.0001.png" 2>/dev/null | sed -n 's/^ *Stats Avg: *//p' | awk '{print ($1+$2+$3)/3}')
  python3 -c "import sys; sys.exit(0 if float('${mean:-0}') > 5 else 1)" &&
    ok "$name: the frame is lit (mean $mean)" || bad "$name: the frame is dark or missing (mean ${mean:-none})"
  for to in pov blender; do
    if "$WATERCAST" export "$s" --to "$to" -o "$T/e_$to" --frames 1 >"$T/out" 2>"$T/err"; then
      [ -n "$(ls -A "$T/e_$to")" ] && ok "$name: export --to $to" || bad "$name: export --to $to wrote nothing"
    else
      bad "$name: export --to $to: $(grep error "$T/err" | head -2)"
    fi
    grep -q reconstructed "$T/err" && bad "$name: export reconstructed"
  done
  entries=$(find "$T/cache" -maxdepth 1 -name '*.patch' -type d | wc -l)
  [ "$entries" -eq "$n" ] || bad "$name: $entries cache entries after render and export, expected $n"
  scene_loop "$name"
}

# The mean absolute difference (idiff's "Mean error", 0-1) between two images.
mean_error() {
  idiff -v -fail 1 "$1" "$2" 2>/dev/null | sed -n 's/^ *Mean error = *//p'
}

# scene_loop NAME: the scene loops seamlessly in time. Its whole loop rendered (subdivision 0,
# the caches of scene_end_to_end) at 64x36 in the `normals` style (the surface's
# shape, deterministic: no sampling noise to hide a jump), then the difference between the last
# and the first frame (the wrap) against the median difference of consecutive frames: within
# 1.5x (issue 22's criterion). As a check that the measure sees a jump, the last frame against
# the middle one is printed beside it.
scene_loop() {
  local name=$1 s="$T/scenes/$1.json" t0 ms nf i
  t0=$(date +%s%N)
  # render authors each frame in memory (no PLY written and read back): the whole loop, the
  # scene's frames.
  if ! "$WATERCAST" render "$s" -o "$T/lp.####.png" --resolution 64x36 --spp 1 --style normals \
    >"$T/out" 2>"$T/err"; then
    bad "$name: render the loop: $(grep error "$T/err" | head -2)"
    return
  fi
  nf=$(find "$T" -maxdepth 1 -name 'lp.*.png' | wc -l)
  ms=$((($(date +%s%N) - t0) / 1000000))
  [ "$nf" -ge 8 ] || { bad "$name: a loop of $nf frames (expected at least 8)"; return; }
  local f=() d=() wrap mid
  for i in $(seq 1 "$nf"); do f+=("$(printf '%s/lp.%04d.png' "$T" "$i")"); done
  for i in $(seq 0 $((nf - 2))); do d+=("$(mean_error "${f[$i]}" "${f[$((i + 1))]}")"); done
  wrap=$(mean_error "${f[$((nf - 1))]}" "${f[0]}")
  mid=$(mean_error "${f[$((nf - 1))]}" "${f[$((nf / 2))]}")
  local verdict
  verdict=$(python3 - "$wrap" "$mid" "${d[@]}" <<'PY'
import statistics, sys
wrap, mid, d = float(sys.argv[1]), float(sys.argv[2]), [float(x) for x in sys.argv[3:]]
med = statistics.median(d)
ok = med > 0 and wrap <= 1.5 * med
print(("ok" if ok else "bad") + f" wrap {wrap:.5f} = {wrap / med:.2f}x the median consecutive "
      f"difference {med:.5f} (range {min(d):.5f}-{max(d):.5f}); last vs middle {mid / med:.2f}x")
PY
)
  case $verdict in
    ok*) ok "$name: loops over $nf frames (${ms} ms): ${verdict#ok }" ;;
    *) bad "$name: does not loop over $nf frames: ${verdict#bad }" ;;
  esac
}
