# The regression images (tests/render_refs/, refreshed by scripts/refresh-render-refs): ONE table
# of styles and how each reference is rendered. Adding a style's reference: one line here, then
# scripts/refresh-render-refs. Source after lib.bash and render_lib.bash.
# Each line: style, then idiff's thresholds: -fail (per channel, 0..1), -failpercent.
REF_STYLES=(
  "photoreal 0.03 1.0"
  "clay 0.03 1.0"
  "normals 0.004 0.1"
  "toon 0.004 2.0"
  "height 0.01 0.5"
  "velocity 0.01 0.5"
  "wireframe 0.004 2.0"
)
# render_ref SCENE STYLE OUT.png: the reference render (frame 2, 64x36, 16 spp, seed 1).
render_ref() {
  "$WATERCAST" --quiet render "$1" -o "$3" --frames 2 --resolution 64x36 --spp 16 --seed 1 \
    --style "$2"
}
