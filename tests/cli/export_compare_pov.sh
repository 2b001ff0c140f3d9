# The POV-Ray export looks as watercast's render (docs/export.md "Comparison"): the comparison
# scenes (tests/export_compare: the sun-lit lake with the duck, the lake under an HDRI with
# the default absorbing water) rendered by watercast (64 spp)
# and by POV-Ray from the export (`povray scene.ini -D`, antialiased, radiosity); per region
# (water, ground, sky, objects: masks from watercast's AOVs) and channel the means agree
# within 15% (the issue's figure for POV-Ray) + 4 standard errors of watercast's mean
# (POV-Ray's image has no Monte Carlo noise but its own spread enters the same formula). The
# water's absorption is a media in the body under the surface (docs/export.md "POV-Ray"):
# before, POV-Ray applied none and the HDRI lake's water was +26% in red. The scenes without a
# ground are not POV-Ray's (docs/export.md: a ray escaping the water downward with nothing
# below leaves the media unabsorbed and sees the sky unscaled).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool povray "POV-Ray 3.7"
need_tool blender "Blender 3.4 (Debian), for its Python reading the images"
need_tool oiiotool "openimageio-tools"
compare_setup "$T/c"
for s in lake lake_hdri; do
  watercast_reference "$T/c" "$s" && render_other "$T/c" "$s" pov || continue
  compare_regions "$T/c" "$s" pov 0.15 4
done
finish
