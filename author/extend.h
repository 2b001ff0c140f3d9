// Extending a patch to any size (thesis Section 4.3, Figure 4.8): the patch is looped, copies
// are tiled in x with the damping-corrected blend until the width is reached, the rows are
// tiled in y, and the result is cropped. Each copy starts at a random frame of the loop so no
// frame shows the same motion twice.
#pragma once
#include <cstdint>

#include "core/patch_source.h"

namespace wc {

// width x height pixels, copies overlapping by `overlap` pixels (less than the patch's width
// and height). Every copy gets its own start frame from `seed` (same seed: bit-identical
// frames). loop_frames: K of the loop made first; -1 picks max(1, T/5); 0 takes src as already
// looping (e.g. the output of make_loop).
PatchSourcePtr make_extend(PatchSourcePtr src, int width, int height, int overlap,
                           std::uint64_t seed, int loop_frames = -1);

// src played from frame `start` (1-based) onwards, wrapping round to frame 1 after the last:
// frame t is src frame ((start - 1 + t - 1) mod T) + 1. For a looping source this is seamless.
PatchSourcePtr make_cyclic_shift(PatchSourcePtr src, int start);

}  // namespace wc
