// The export frame loop (`watercast export`, docs/export.md): authors each frame of the range
// once, in memory (AuthoredFrames, the loop `author` and `render` use), and hands every
// surface of it to every requested exporter (exporter.h: one per target and surface). One target
// writes into DIR itself, several into DIR/<target>/. The folder appears only when complete
// (ResumableDir: built as .DIR.partial, resumable after a kill with resume = true).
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

// What an export's --resume manifest holds (core/resume_dir.h) for these frames and targets:
// `watercast farm --export` (apps/farm_export.cpp) seeds the folder of a whole-range export
// with the frames its array tasks wrote, so that a resumed export writes only the shared files.
Json export_resume_key(const Scene& scene, const FrameRange& range,
                       const std::vector<std::string>& targets);

// "pov,vdb" and repeated --to values -> the list, in the table's order, without repeats.
std::vector<std::string> parse_export_targets(const std::vector<std::string>& values);

}  // namespace wc
