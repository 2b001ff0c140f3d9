// Compositing one patch inside another (thesis Section 4.1, Figures 4.4-4.5, eq. 4.6): alpha
// is a square gradient, 1 at a centre c and 0 on the placed patch's border, with the same
// damping correction as the blend; or (hot springs, Section 4.7) the placed patch's values are
// added to the base, faded in with the same square gradient weight (so the footprint has no
// edge). `blend` in (0, 1] is the blend width: the weight is min(1, alpha / blend), so 1 fades
// over the whole way from the border to the centre (eq. 4.6 itself) and 0.25 over the outer
// quarter of it.
#pragma once
#include <string>

#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

enum class CompositeMode { Gradient, Additive };

// inner placed with its top-left pixel at (x, y) of base; it must lie inside base, and the two
// must agree in fps (frames: the shorter). Gradient: h = (1-alpha) h_base + alpha h_inner,
// corrected per pixel (eqs. 4.3-4.6), centre (cx, cy) in fractions of the inner patch, in
// (0, 1). Additive: h = h_base + gain * w * h_inner for height, sfs, u and v, foam =
// clamp(foam_base + gain * w * foam_inner, 0, 1), w = min(1, alpha / blend) with alpha the
// square gradient about the same centre (in gradient mode alpha is replaced by that w too).
// cache_key (author/shot_cache.h): where gradient mode's weights are kept for the shot.
PatchSourcePtr make_composite(PatchSourcePtr base, PatchSourcePtr inner, int x, int y,
                              CompositeMode mode, double cx = 0.5, double cy = 0.5,
                              double gain = 1.0, double blend = 1.0,
                              const std::string& cache_key = "");

// min(1, alpha / blend) of the square gradient: the composite's weight.
Field composite_weight(int w, int h, double cx, double cy, double blend);

// The square gradient of eq. 4.6 over a w x h patch: 1 at (cx (w-1), cy (h-1)), falling
// linearly along every ray from the centre to 0 at the border pixels.
Field square_gradient(int w, int h, double cx, double cy);

// A scene's composite definition (docs/scenes.md), its keys checked field by field: {"op":
// "composite", "base", "inner", "x", "y", "mode", "centre", "gain", "blend"}.
PatchSourcePtr make_composite_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
