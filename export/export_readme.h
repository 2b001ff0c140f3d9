// README.md of an export folder (docs/export.md "Layout"): what is in it and the commands that
// use it, whatever the targets: a header (the scene, the frames, the layout), each target's
// section (Exporter::readme) and, when the scene has set pieces, the set's files.
#pragma once
#include <string>
#include <vector>

#include "author/scene.h"
#include "core/frame_range.h"

namespace wc {

std::string export_readme(const Scene& scene, FrameRange span,
                          const std::vector<std::string>& targets,
                          const std::vector<std::string>& sections, bool set_pieces);

}  // namespace wc
