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

namespace wc {

// What the frames of a folder `author` wrote are made from, recorded in its author.json
// ("authored_from") so that `render --from DIR` can refuse a folder of another scene or other
// settings: the scene's sections that shape the water and the objects, as written (fps,
// frames, sources, surface, surfaces, global_flow, objects), and the absolute paths of the
// inputs it reads. Null for a scene without a file (parsed in memory).
Json authoring_settings(const Scene& scene);
// The first difference between two authoring_settings, "surface.subdivision (1 there, 2
// here)"; empty when they agree.
std::string authoring_difference(const Json& there, const Json& here);

}  // namespace wc
