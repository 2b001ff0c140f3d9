// Cropping a water patch in space and time: the sub-regions of one reconstruction used in the
// thesis scenes (Section 4.7, the "bubbly" and "wavy" parts of the water feature).
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// The region x,y,w,h (pixels; x the column, y the row, 0-based) of frames
// first_frame .. first_frame+frames-1 (1-based; frames = 0 means to the last frame).
// Throws wc::Error naming the value that does not fit the source.
PatchSourcePtr make_crop(PatchSourcePtr src, int x, int y, int w, int h, int first_frame = 1,
                         int frames = 0);

// A scene's crop definition (docs/scenes.md), its keys checked field by field: {"op": "crop",
// "input", "x", "y", "width", "height", "first_frame", "frames"}.
PatchSourcePtr make_crop_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
