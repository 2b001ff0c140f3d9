// What `watercast author`'s output depends on, for --resume and for merging frames into an
// existing output (core/resume_dir.h adds the frame range): the scene file's bytes, the
// surface file format, every input the scene reads (Scene::inputs: each patch
// folder a source opens, named or inline at any depth, by input_identity: every file in it;
// object models; the HDRI) and the program.
#pragma once
#include "author/compact_frames.h"
#include "author/scene.h"
#include "core/json_io.h"

namespace wc {

Json author_resume_key(const Scene& scene, SurfaceFormat format);

}  // namespace wc
