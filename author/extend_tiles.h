// The extension's tiling evaluated directly (author/extend.cpp): nx × ny copies of a looping
// patch, each from its own start frame, blended in x within each row of copies and the rows
// blended in y (the damping-corrected blend of eqs. 4.1–4.5, corrected_blend_weights), cropped
// to width × height from the top left. Equal, pixel for pixel, to the tree of make_blend calls
// (row = blend(blend(c1, c2), c3)..., rows blended in turn) whenever the overlaps of one copy do
// not meet (patch width and height at least twice the overlap): then every blend's overlap
// reads plain copies (x) or plain rows (y). Unlike the tree it costs O(output pixels) a frame
// and its statistics read only the overlaps (the tree's k-th blend computed the whole of the
// blends before it, every frame of its statistics pass: cubic in the side).
#pragma once
#include <string>
#include <vector>

#include "core/patch_source.h"

namespace wc {

// starts: ny rows of nx start frames (1-based, of looped). Requires w >= 2·overlap when nx > 1
// and h >= 2·overlap when ny > 1, width <= nx·(w - overlap) + overlap, height likewise.
// cache_key (author/shot_cache.h): where the seams' weights are kept for the shot.
PatchSourcePtr make_tiled_extension(PatchSourcePtr looped, int width, int height, int overlap,
                                    int nx, int ny, std::vector<int> starts,
                                    std::string cache_key = "");

}  // namespace wc
