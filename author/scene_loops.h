// Whether a scene's frames loop (docs/scenes.md "The example scenes"): a source's frames loop
// when its chain in time ends in a `loop` op or an `extend` (which loops its tiles), through
// ops that keep the period (a crop of frames, a time stretch or a retime without `loop` break
// it); a patch or a recon is a clip as filmed. Read from the scene file's JSON, so it is known
// before any source is opened (`watercast info`), and kept as Scene::loops.
#pragma once
#include "core/json_io.h"

namespace wc {

// Whether source definition `def` (a name in `sources` or an inline op) loops.
bool source_loops(const Json& def, const Json& sources);

}  // namespace wc
