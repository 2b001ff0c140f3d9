#!/usr/bin/env bash
# The converged comparison (docs/export.md "Comparison"), not part of the suite:
#   WATERCAST=build/bin/watercast tests/export_compare/measure.sh OUT TARGET WC_SPP OTHER_SPP [SCENES...]
# renders the comparison scenes (default: furnace opaque lake lake_hdri; also demo fountain)
# with watercast at WC_SPP and with TARGET (blender: Cycles at OTHER_SPP samples; pov:
# POV-Ray, OTHER_SPP ignored) at the scenes' sizes (64x40, 96x60, 160x90), prints the region
# means (tests/cli/export_compare.py, TOL 0.05 for blender, 0.15 for pov, K 4) and keeps the
# images in OUT (SCENE.beauty.exr, SCENE.TARGET.exr and 2x sRGB PNGs SCENE.beauty.png and
# SCENE.TARGET.png).
set -u
out=$1 target=$2 wc_spp=$3 other_spp=$4
shift 4
scenes=${*:-furnace opaque lake lake_hdri}
SOURCE_DIR=$(cd "$(dirname "$0")/../.." && pwd)
export SOURCE_DIR WATERCAST=${WATERCAST:-$SOURCE_DIR/build/bin/watercast}
. "$SOURCE_DIR/tests/cli/lib.bash"
. "$SOURCE_DIR/tests/cli/export_compare_lib.bash"
mkdir -p "$out"
out=$(cd "$out" && pwd)
[ -f "$out/flow.patch/patch.json" ] || compare_setup "$out"
tol=0.05
[ "$target" = pov ] && tol=0.15
for s in $scenes; do
  [ -f "$out/$s.beauty.exr" ] && [ "$(cat "$out/$s.wc_spp" 2>/dev/null)" = "$wc_spp" ] ||
    { watercast_reference "$out" "$s" "$wc_spp" && echo "$wc_spp" >"$out/$s.wc_spp"; }
  start=$(date +%s)
  render_other "$out" "$s" "$target" "$other_spp" || continue
  echo "$target $s: rendered in $(($(date +%s) - start)) s"
  case $s in  # the set pieces' region: every opaque pixel not an object's (the ducks' 0.8)
    demo) compare_regions "$out" "$s" "$target" "$tol" 4 objects=0.8,0.8,0.8 set ;;
    fountain) compare_regions "$out" "$s" "$target" "$tol" 4 objects= set ;;
    *) compare_regions "$out" "$s" "$target" "$tol" 4 ;;
  esac
  size=$(oiiotool --info "$out/$s.beauty.exr" | awk '{print $3 * 2 "x" $5 * 2}')
  for im in beauty "$target"; do
    oiiotool "$out/$s.$im.exr" --ch R,G,B --resize "$size" --colorconvert linear sRGB -d uint8 \
      -o "$out/$s.$im.png" >/dev/null 2>&1
  done
done
finish
