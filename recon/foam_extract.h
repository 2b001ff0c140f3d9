// Foam maps (thesis Section 4.5): pixels brighter than a threshold are foam, their
// luminance rescaled to [0,1]; all others 0. An optional mask restricts it to a region.
#pragma once
#include "core/field.h"

namespace wc {

struct FoamParams {
  float threshold = 0.5f;  // luminance in [0,1]
};

// brightness in [0,1]; mask (optional, same size, >0.5 = allowed) may be empty.
Field extract_foam(const Field& brightness, const FoamParams& p, const Field& mask = Field());

}  // namespace wc
