// Playing a water patch at another frame rate (thesis Section 4.7: its scenes combine clips
// filmed at different rates; blend, composite and a scene's surfaces need one rate): the
// patch resampled in time by fps / fps_in (linear in time, author/stretch.h, first and last
// frames kept in place), so it lasts as long in seconds and every velocity keeps its speed
// in pixels a second (in pixels a frame it is divided by the time stretch as applied).
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// src at `fps` frames a second (positive, finite).
PatchSourcePtr make_retime(PatchSourcePtr src, double fps);

// A scene's retime definition (docs/scenes.md): {"op": "retime", "input", "fps"}.
PatchSourcePtr make_retime_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
