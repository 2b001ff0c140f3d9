// Assembling the parts of `watercast farm --export` (see farm_export.h).
#include "apps/farm_export.h"

#include <system_error>

#include "core/error.h"
#include "core/json_io.h"
#include "core/resume_dir.h"
#include "export/export_run.h"

namespace wc::app {

namespace fs = std::filesystem;

namespace {

bool hidden(const fs::path& p) {
  const std::string n = p.filename().string();
  return !n.empty() && n[0] == '.';
}

// Every visible file of a part (its frames and its own copies of the shared files, which the
// resumed export rewrites) linked into `to` unless `to` has it already; export.json is the
// part's own and is not taken.
void link_part(const fs::path& part, const fs::path& to) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(part, ec), end; it != end; it.increment(ec)) {
    if (ec) break;
    if (hidden(it->path())) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    const fs::path rel = it->path().lexically_relative(part), dest = to / rel;
    if (it->is_directory(ec)) {
      fs::create_directories(dest, ec);
      if (ec) throw Error(dest.string() + ": cannot create (" + ec.message() + ")");
      continue;
    }
    if (!it->is_regular_file(ec) || rel == "export.json" || fs::exists(dest, ec)) continue;
    fs::create_hard_link(it->path(), dest, ec);
    if (ec) {  // another file system: a copy
      ec.clear();
      fs::copy_file(it->path(), dest, ec);
    }
    if (ec)
      throw Error(dest.string() + ": cannot link or copy " + it->path().string() + " (" +
                  ec.message() + ")");
  }
  if (ec) throw Error(part.string() + ": cannot read (" + ec.message() + ")");
}

}  // namespace

fs::path farm_export_part(const FarmPaths& paths, int task) {
  return paths.log_dir / ("part." + std::to_string(task));
}

bool farm_export_part_done(const FarmPaths& paths, int task) {
  std::error_code ec;
  return fs::is_regular_file(farm_export_part(paths, task) / "export.json", ec);
}

void farm_export_assemble(const Scene& scene, const fs::path& out,
                          const std::vector<std::string>& targets,
                          const std::vector<FarmChunk>& chunks, const FarmPaths& paths) {
  if (chunks.empty()) throw Error("farm: no frames to assemble");
  for (const FarmChunk& c : chunks)
    if (!farm_export_part_done(paths, c.task))
      throw Error("task " + std::to_string(c.task) + " (frames " + std::to_string(c.frames.first) +
                  "-" + std::to_string(c.frames.last) + "): its export " +
                  farm_export_part(paths, c.task).string() +
                  " is not complete; resubmit the script (sbatch " + paths.script.string() + ")");
  const FrameRange range{chunks.front().frames.first, chunks.back().frames.last};
  // The partial folder of the whole-range export, as ResumableDir leaves it after a kill:
  // its manifest and complete files. An existing DIR of the same scene keeps its frames
  // outside the range (core/resume_dir.h).
  const fs::path staging =
      seed_partial_dir(out, "export", export_resume_key(scene, targets), range);
  for (const FarmChunk& c : chunks) link_part(farm_export_part(paths, c.task), staging);
  std::error_code ec;
  ExportResult r;
  try {
    r = export_scene(scene, out, targets, range, true);
  } catch (...) {  // refused before it took the folder over (DIR of another scene)
    fs::remove_all(staging, ec);
    throw;
  }
  if (r.frames_written != 0)
    throw Error("farm: assembling " + out.string() + " wrote " + std::to_string(r.frames_written) +
                " frame(s) the tasks should have written");
  for (const FarmChunk& c : chunks) fs::remove_all(farm_export_part(paths, c.task), ec);
}

}  // namespace wc::app
