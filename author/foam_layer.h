// Foam layers (thesis Section 4.5) laid over a surface the way the surface itself is built:
// a layer smaller than the surface's grid is tiled like `extend` (looped, copies with their
// own start frames blended across their overlaps) instead of being stretched over it, a
// larger one is cropped, and a layer with fewer frames than the surface is looped (Section
// 4.3) and played round, so a short foam clip neither stretches nor runs out.
#pragma once
#include <cstdint>

#include "core/patch_source.h"

namespace wc {

// `layer` prepared for a width × height grid played for `frames` frames; `seed` picks the
// tiles' start frames.
PatchSourcePtr tile_foam_layer(PatchSourcePtr layer, int width, int height, int frames,
                               std::uint64_t seed);

// The frame of a prepared layer shown at surface frame t (1-based): t played round its loop.
int foam_layer_frame(const PatchSource& layer, int t);

}  // namespace wc
