// Global flow (thesis Section 4.4): a constant velocity vector added to every grid point of a
// patch's velocity field (the rubber-duck stream, Figure 4.19).
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// u, v in pixels per frame, finite.
PatchSourcePtr make_global_flow(PatchSourcePtr src, double u, double v);

// A scene's global_flow definition (docs/scenes.md), its keys checked field by field: {"op":
// "global_flow", "input", "flow"}.
PatchSourcePtr make_global_flow_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
