// `watercast farm --export` (docs/farm.md, "Exports"): array task N exports its frames into a
// folder of its own, <stem>.farm/part.N (a complete `watercast export --frames a-b --resume`
// folder: atomic, resumable, locked while written), because an export folder is one unit
// (core/resume_dir.h: built as .DIR.partial and renamed into place, locked by one writer). Once
// every task is done the parts are assembled into DIR: their frame files are hard-linked into
// the partial folder of a whole-range export, seeded with that export's --resume manifest, and
// that export is resumed in this process: every frame is found complete, so it writes only the
// files that name every frame (scene.pov, load.py, export.json...) and renames the folder into
// place. DIR is then the folder a one-process `watercast export` of the range writes.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "author/scene.h"
#include "apps/farm_script.h"

namespace wc::app {

// The folder array task `task` exports into.
std::filesystem::path farm_export_part(const FarmPaths& paths, int task);
// True when that folder is a complete export (renamed into place: its export.json exists).
bool farm_export_part_done(const FarmPaths& paths, int task);

// Builds `out` from the parts of every chunk (each must be done: Error naming the first task
// that is not) and removes the parts.
void farm_export_assemble(const Scene& scene, const std::filesystem::path& out,
                          const std::vector<std::string>& targets,
                          const std::vector<FarmChunk>& chunks, const FarmPaths& paths);

}  // namespace wc::app
