// Stretching a water patch in space and time (thesis Section 4.7: the waterfall's lower
// section is a stretched patch).
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// Resamples src to round(w*sx) x round(h*sy) pixels and round(T*st) frames, bilinear in space
// and linear in time, with the first and last samples of every axis kept in place (docs/
// authoring_ops.md). Velocities scale with the stretch: u by the x stretch, v by the y stretch,
// both divided by the time stretch (the stretch as applied: (W'-1)/(w-1), equal to sx up to
// the rounding of the output size). Factors must be positive and finite.
PatchSourcePtr make_stretch(PatchSourcePtr src, double sx, double sy, double st);

// A scene's stretch definition (docs/scenes.md), its keys checked field by field: {"op": "stretch",
// "input", "x", "y", "time"}.
PatchSourcePtr make_stretch_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
