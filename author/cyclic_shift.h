// A patch played from another start frame, wrapping round (the copies of `extend`, thesis
// Section 4.3, each start from their own frame of the loop; the scene's "shift" operation).
#pragma once
#include "author/source_parse.h"
#include "core/patch_source.h"

namespace wc {

// src played from frame `start` (1-based) onwards, wrapping round to frame 1 after the last:
// frame t is src frame ((start - 1 + t - 1) mod T) + 1. For a looping source this is seamless.
PatchSourcePtr make_cyclic_shift(PatchSourcePtr src, int start);

// {"op": "shift", "input", "start"}: make_cyclic_shift.
PatchSourcePtr make_shift_source(const JsonView& def, const SourceRef& ref);

}  // namespace wc
