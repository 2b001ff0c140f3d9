// The authored frame's data maps in the surface's (s,t) space (docs/export.md, EXR): pixel
// (i, j) of a w×h map is at s = i/(w-1) (i/w on a disc or ring, whose s wraps round),
// t = 1 - j/(h-1), the same convention as foam.####.exr (docs/authoring.md), sampled
// bilinearly from the shaped grid (column s·(W-1), row (1-t)·(H-1)).
#pragma once
#include "core/field.h"
#include "export/exporter.h"

namespace wc {

struct StMaps {
  Field height;  // world units along the base normal (patch height × height_scale × scale)
  Field vel_x, vel_y, vel_z;  // world units per second (world axes)
  Field foam;                 // opacity 0..1
};

// w, h >= 2 (w >= 1 on a closed surface).
StMaps make_st_maps(const FrameData& f, const SurfaceSettings& surface, bool wrap_x, int w, int h);

}  // namespace wc
