// The authoring frame loop (`watercast author`, docs/authoring.md): for each frame of the
// scene, the surface's source frame (the lazy tree of operations; temporal statistics come
// from the sources' cached streaming passes), foam layers composited, shaped onto the base,
// refined by OpenSubdiv, written as DIR/surface.####.ply and DIR/foam.####.exr; objects
// advected and their transforms collected into DIR/objects.json. One frame is held at a
// time, so memory does not grow with the number of frames. The folder appears only when
// every file is written (ResumableDir: built as .DIR.partial, resumable after a kill).
#pragma once
#include <filesystem>
#include <optional>

#include "author/compact_frames.h"
#include "author/scene.h"
#include "core/frame_range.h"

namespace wc {

struct AuthorResult {
  FrameRange frames;
  std::size_t vertices = 0, triangles = 0;
  double seconds = 0;
};

// Writes the authored output of `frames` (default: the scene's range) into out_dir. With
// resume, the complete frame files of an interrupted run of the same scene, range and
// program are kept (docs/reliability.md "Resume"); the output is bit-identical to an
// uninterrupted run's (but for author.json's seconds). An existing out_dir of the same
// scene and program keeps its frames outside `frames` (core/resume_dir.h). `format`: the
// surface as PLY or in the compact form (author/compact_frames.h).
AuthorResult author_scene(const Scene& scene, const std::filesystem::path& out_dir,
                          std::optional<FrameRange> frames = std::nullopt, bool resume = false,
                          SurfaceFormat format = SurfaceFormat::Ply);

}  // namespace wc
