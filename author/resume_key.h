// What `watercast author`'s output depends on, for --resume (core/resume_dir.h): the scene
// file's bytes, the frame range, every input the scene reads (Scene::inputs: each patch
// folder a source opens, named or inline at any depth, by input_identity: every file in it;
// object models; the HDRI) and the program.
#pragma once
#include "author/scene.h"
#include "core/json_io.h"

namespace wc {

Json author_resume_key(const Scene& scene, const FrameRange& range);

}  // namespace wc
