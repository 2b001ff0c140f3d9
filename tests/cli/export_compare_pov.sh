# The POV-Ray export looks as watercast's render (docs/export.md "Comparison"): the comparison
# scenes with a ground (tests/export_compare: the sun-lit lake with the duck, the lake under
# an HDRI) rendered by watercast (64x40, 64 spp) and by POV-Ray from the export (`povray
# scene.ini -D`, antialiased, radiosity); per region (water, ground, sky, objects: masks
# from watercast's AOVs) and channel the means agree within 15% (the issue's figure for
# POV-Ray) + 4 standard errors of watercast's mean (POV-Ray's image has no Monte Carlo noise
# but its own spread enters the same formula). The scenes without a ground are not POV-Ray's
# (docs/export.md: POV-Ray cannot make the water a half-space), and POV-Ray applies no
# interior fade on the open water surface (docs/export.md), so the HDRI lake is compared
# with clear water (its absorbing version differs by +26% in the water's red).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/export_compare_lib.bash"
need_tool povray "POV-Ray 3.7"
need_tool blender "Blender 3.4 (Debian), for its Python reading the images"
need_tool oiiotool "openimageio-tools"
compare_setup "$T/c"
sed 's/"hdri_rotation": 30}/"hdri_rotation": 30, "water_absorption": [0, 0, 0], "water_color": [0, 0, 0]}/' \
  "$T/c/lake_hdri.json" >"$T/c/lake_hdri_clear.json"
grep -q '"water_absorption": \[0, 0, 0\]' "$T/c/lake_hdri_clear.json" || bad "lake_hdri_clear.json: not made"
for s in lake lake_hdri_clear; do
  watercast_reference "$T/c" "$s" && render_other "$T/c" "$s" pov || continue
  compare_regions "$T/c" "$s" pov 0.15 4
done
finish
