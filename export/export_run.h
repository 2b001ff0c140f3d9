// The export frame loop (`watercast export`, docs/export.md): authors each frame of the range
// once, in memory (AuthoredFrames, the loop `author` and `render` use), and hands every
// surface of it to every requested exporter (exporter.h: one per target and surface). Every
// target writes into DIR itself, whatever their number (docs/export.md "Layout"), with the set
// pieces (set.obj), README.md and export.json once. The folder appears only when complete
// (ResumableDir: built as .DIR.partial, resumable after a kill with resume = true). Onto an
// existing export of the same scene, inputs and targets, a range adds or replaces its frames
// and keeps the others (refused, one line, when they differ unless the range covers every
// frame the folder holds); the files that name every frame then cover them all.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "author/scene.h"
#include "core/frame_range.h"

namespace wc {

struct ExportResult {
  FrameRange frames;
  std::vector<std::string> targets;
  std::size_t vertices = 0, triangles = 0;
  int frames_written = 0;  // not counting those kept from an interrupted run
  double seconds = 0;
};

// targets: names from exporter_names() (UsageError otherwise), at least one, no repeats.
ExportResult export_scene(const Scene& scene, const std::filesystem::path& out_dir,
                          const std::vector<std::string>& targets,
                          std::optional<FrameRange> frames = std::nullopt, bool resume = false);

// What export_scene checks before any work, for `watercast farm --export` before it writes a
// script: the folder (its parent writable, nothing in it watercast did not write) and every
// target's settings for every surface (their memory included).
void check_export(const Scene& scene, const std::filesystem::path& out_dir,
                  const std::vector<std::string>& targets);

// What an export of these targets depends on (core/resume_dir.h's key: its --resume manifest
// adds the range; the folder's record of its frames holds it as is, so an export onto it with
// the same key adds or replaces frames): `watercast farm --export` (apps/farm_export.cpp)
// seeds the folder of a whole-range export with the frames its array tasks wrote
// (seed_partial_dir), so that a resumed export writes only the shared files.
Json export_resume_key(const Scene& scene, const std::vector<std::string>& targets);

// "pov,vdb" and repeated --to values -> the list, in the table's order, without repeats.
std::vector<std::string> parse_export_targets(const std::vector<std::string>& values);

}  // namespace wc
