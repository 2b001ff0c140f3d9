// Global flow (thesis Section 4.4): a constant velocity vector added to every grid point of a
// patch's velocity field (the rubber-duck stream, Figure 4.19).
#pragma once
#include "core/patch_source.h"

namespace wc {

// u, v in pixels per frame, finite.
PatchSourcePtr make_global_flow(PatchSourcePtr src, double u, double v);

}  // namespace wc
