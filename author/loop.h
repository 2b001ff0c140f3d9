// Seamless looping in time (thesis Section 4.3, Figure 4.9): the first K frames are blended
// over the last K, the damping corrected with per-frame spatial statistics (eqs. 4.2-4.5 with
// x replaced by t and the statistics taken over x and y), along the seam's speed and profile
// chosen to keep every step through it near an ordinary one (author/loop_profile.h).
#pragma once
#include "author/loop_points.h"
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// T - K frames; playing frame 1 after frame T - K continues the motion without a jump.
// Requires 1 <= K <= T/2.
PatchSourcePtr make_loop(PatchSourcePtr src, int K);

// The loop over source frames c.start..c.start+c.length-1 with overlap c.overlap (a choice of
// choose_loop, or a manual one), which it remembers for chosen_loop_of.
PatchSourcePtr make_chosen_loop(PatchSourcePtr src, const LoopChoice& c);
// The choice a loop source was made with (null for any other source).
const LoopChoice* chosen_loop_of(const PatchSource& s);

// A scene's loop definition (docs/scenes.md), its keys checked field by field: {"op": "loop",
// "input", "overlap", "min_frames"}: a fixed overlap, or "auto" / [min, max] for the seam of least
// cost (author/loop_points.h).
PatchSourcePtr make_loop_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
