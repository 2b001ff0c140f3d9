# The Blender export looks as watercast's render (docs/export.md "Comparison"): the comparison
# scenes (tests/export_compare: white furnace, opaque water, the sun-lit lake with the duck,
# the same lake without a bed (deep), the lake under an HDRI) rendered by watercast and by Cycles from the export (`blender -b
# load.py -- --render-frame 2 --output x.exr`), both at 64x40 and 64 spp; per region (water,
# ground, sky, objects: masks from watercast's albedo and Z AOVs) and channel the means agree
# within 5% (the issue's converged figure) + 4 standard errors of the difference of the means
# (from each image's pixel spread over the region / sqrt(pixels): at 64 spp this allowance
# is 0.3-3% of the means); the furnace's water is 1 +- 2% and the opaque water 0.0204 +- 3%
# in both.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool blender "Blender 3.4 (Debian)"
need_tool oiiotool "openimageio-tools"
compare_setup "$T/c"
for s in furnace opaque lake deep lake_hdri; do
  watercast_reference "$T/c" "$s" && render_other "$T/c" "$s" blender || continue
  case $s in
    furnace) compare_regions "$T/c" "$s" blender 0.05 4 water=1,0.02 sky=1,0.02 ;;
    opaque) compare_regions "$T/c" "$s" blender 0.05 4 water=0.0204,0.03 ;;
    *) compare_regions "$T/c" "$s" blender 0.05 4 ;;
  esac
done
finish
