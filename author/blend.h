// Blending two overlapping water patches (thesis Section 4.1, eqs. 4.1-4.5): a linear blend
// across the overlap, alpha = x/N (eq. 4.2), then per pixel the blend is rescaled about its
// temporal mean so its temporal standard deviation is (1-alpha) sigma_A + alpha sigma_B
// (eq. 4.3), which removes the damping a plain average causes (figures 4.2-4.3).
#pragma once
#include <array>
#include <memory>
#include <string>

#include "author/blend_weights.h"
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

enum class BlendAxis { X, Y };

// b placed after a along `axis`, overlapping by `overlap` pixels (1 <= overlap <= the extent
// of either along the axis); output width wA + wB - N (x) or height hA + hB - N (y). The
// patches must agree in the other dimension and in fps; the output has the frame count of the
// shorter one (the longer is cut to its first frames). Applied to height, sfs, u, v and foam
// (foam clamped to [0, 1]). damping_correction = false gives the plain linear blend (4.1).
// cache_key (author/shot_cache.h): where the corrected weights are kept for the shot ("": in
// this process only).
PatchSourcePtr make_blend(PatchSourcePtr a, PatchSourcePtr b, BlendAxis axis, int overlap,
                          bool damping_correction = true, const std::string& cache_key = "");

// Region of a source: the pixels x0..x0+w-1, y0..y0+h-1.
struct Region {
  int x0 = 0, y0 = 0, w = 0, h = 0;
};

// One streaming pass over frames 1..frames of a (over region ra) and b (over rb, same size as
// ra): temporal means, standard deviations and covariance per pixel and channel, turned into
// blend weights for the per-pixel alpha (alpha.width() x alpha.height() = region size).
// Without the correction: wa = 1 - alpha, wb = alpha, c = 0.
BlendWeights corrected_blend_weights(const PatchSource& a, Region ra, const PatchSource& b,
                                     Region rb, const Field& alpha, int frames,
                                     bool damping_correction);

// A scene's blend definition (docs/scenes.md), its keys checked field by field: {"op": "blend",
// "inputs", "axis", "overlap", "damping_correction"}: two or more inputs joined left to right (x)
// or top to bottom (y), one overlap for every join or one per join.
PatchSourcePtr make_blend_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
