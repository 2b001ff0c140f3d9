// Extending a patch to any size (thesis Section 4.3, Figure 4.8): the patch is looped, copies
// are tiled in x with the damping-corrected blend until the width is reached, the rows are
// tiled in y, and the result is cropped. Each copy starts at a random frame of the loop so no
// frame shows the same motion twice.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// width x height pixels, copies overlapping by `overlap` pixels (less than the patch's width
// and height). Every copy gets its own start frame from `seed` (same seed: bit-identical
// frames). loop_frames: K of the loop made first; -1 picks max(1, T/5); 0 takes src as already
// looping (e.g. the output of make_loop).
// cache_key (author/shot_cache.h): where the seams' weights are kept for the shot.
PatchSourcePtr make_extend(PatchSourcePtr src, int width, int height, int overlap,
                           std::uint64_t seed, int loop_frames = -1,
                           const std::string& cache_key = "");

// The extension as the tree of blends of fig. 4.8: in each row of copies
// row = blend(blend(c1, c2), c3)..., the rows blended in turn, cropped from the top left;
// copy (r, i) is `looped` from frame start[r * nx + i]. make_extend uses it when a copy's two
// overlaps meet (overlap > half the patch); it is also the reference the direct evaluation is
// tested against. Its cost grows with the cube of the side (every blend's statistics pass
// computes the blends before it).
PatchSourcePtr make_extend_blend_tree(PatchSourcePtr looped, int width, int height, int overlap,
                                      int nx, int ny, const std::vector<int>& start,
                                      const std::string& cache_key = "");

// A scene's extend definition (docs/scenes.md), its keys checked field by field: {"op": "extend",
// "input", "width", "height", "overlap", "seed", "loop_frames"}.
PatchSourcePtr make_extend_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
