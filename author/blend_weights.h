// The weights of a damping-corrected blend (thesis eqs. 4.1-4.5, author/blend.h), plain data:
// what blend, composite and extend's seams compute once per shot and the per-shot cache
// (author/shot_cache.h) stores.
#pragma once
#include <array>

#include "core/field.h"
#include "core/patch_source.h"

namespace wc {

// The per-pixel form of a corrected blend over a region, shared by blend and composite:
// out = wa * A + wb * B + c for every channel, i.e. eq. 4.5 with
// s = sigma_target / sigma_blend, wa = s (1 - alpha), wb = s alpha, c = mu (1 - s).
struct BlendWeights {
  int width = 0, height = 0;
  // Per channel (height, sfs, u, v, foam), width x height.
  std::array<Field, kPatchChannels> wa, wb, c;
};

}  // namespace wc
