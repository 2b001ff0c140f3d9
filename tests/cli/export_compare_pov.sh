# The POV-Ray export looks as watercast's render (docs/export.md "Comparison"): the comparison
# scenes (tests/export_compare: the white furnace, opaque water, the sun-lit lake with the duck,
# the same lake without a bed (`deep`: ground false, nothing under the water), the lake under an
# HDRI with the default absorbing water) rendered by watercast (64 spp) and by POV-Ray from the
# export (`povray scene.ini -D`, antialiased, radiosity); per region (water, ground, sky,
# objects: masks from watercast's AOVs) and channel the means agree within 15% (the issue's
# figure for POV-Ray) + 4 standard errors of watercast's mean (POV-Ray's image has no Monte
# Carlo noise but its own spread enters the same formula); the furnace's water is 1 +- 2% and
# the opaque water 0.0204 +- 3% in both. The water's absorption is a media in the body under
# the surface (docs/export.md "POV-Ray"): before, POV-Ray applied none and the HDRI lake's water
# was +26% in red. The scenes without a ground: the export closes the half-space with an
# emitting floor just under the water (export/export_pov.cpp deep_emission); before, a ray
# leaving the open column downward saw the sky unscaled and unabsorbed (measured: furnace
# water 0.774, opaque 0.754, deep +700% in red).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool povray "POV-Ray 3.7"
need_tool blender "Blender 3.4 (Debian), for its Python reading the images"
need_tool oiiotool "openimageio-tools"
compare_setup "$T/c"
for s in furnace opaque lake deep lake_hdri; do
  watercast_reference "$T/c" "$s" && render_other "$T/c" "$s" pov || continue
  case $s in
    furnace) compare_regions "$T/c" "$s" pov 0.15 4 water=1,0.02 sky=1,0.02 ;;
    opaque) compare_regions "$T/c" "$s" pov 0.15 4 water=0.0204,0.03 ;;
    *) compare_regions "$T/c" "$s" pov 0.15 4 ;;
  esac
done
finish
