// Playing a water patch at another frame rate (thesis Section 4.7: its scenes combine clips
// filmed at different rates; blend, composite and a scene's surfaces need one rate): the
// patch resampled in time by fps / fps_in (linear in time, author/stretch.h, first and last
// frames kept in place), so it lasts as long in seconds and every velocity keeps its speed
// in pixels a second (in pixels a frame it is divided by the time stretch as applied).
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// src at `fps` frames a second (positive, finite). periodic: src loops (its last frame is
// followed by its first), so it is sampled round the loop, round(T fps / fps_in) frames each
// (T / T') source frames apart, the step from the last to the first included, and the result
// loops as seamlessly as src; otherwise its first and last frames are kept (make_stretch).
PatchSourcePtr make_retime(PatchSourcePtr src, double fps, bool periodic = false);

// A scene's retime definition (docs/scenes.md): {"op": "retime", "input", "fps", "loop"
// (false; true: the input loops, sample it round the loop)}.
PatchSourcePtr make_retime_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
