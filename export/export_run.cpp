// The export frame loop (see export_run.h).
#include "export/export_run.h"

#include <algorithm>
#include <memory>
#include <system_error>

#include "author/authored_frames.h"
#include "author/objects.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/patch_source.h"
#include "core/progress.h"
#include "core/resume_dir.h"
#include "export/exporter.h"

namespace wc {

namespace fs = std::filesystem;

std::vector<std::string> parse_export_targets(const std::vector<std::string>& values) {
  std::vector<std::string> asked;
  for (const std::string& v : values) {
    std::size_t b = 0;
    while (b <= v.size()) {
      const std::size_t e = std::min(v.find(',', b), v.size());
      const std::string name = v.substr(b, e - b);
      if (name.empty()) throw UsageError("--to: empty target in '" + v + "'");
      make_exporter(name);  // throws on an unknown name
      asked.push_back(name);
      b = e + 1;
    }
  }
  if (asked.empty()) throw UsageError("--to: expected a target (pov, blender, vdb, exr)");
  std::vector<std::string> out;
  for (const std::string& n : exporter_names())
    if (std::find(asked.begin(), asked.end(), n) != asked.end()) out.push_back(n);
  return out;
}

namespace {

// What the output depends on, for --resume (as author's, plus the targets).
Json resume_key(const Scene& scene, const FrameRange& range, const std::vector<std::string>& t) {
  Json patches = Json::object();
  for (const auto& [name, src] : scene.sources)
    if (const auto* disk = dynamic_cast<const DiskPatchSource*>(src.get()))
      patches[name] = text_hash(patch_info_to_json(disk->info()).dump());
  std::error_code ec;
  const Json content = fs::is_regular_file(scene.file, ec) ? Json(file_hash(scene.file)) : Json();
  Json inputs = Json::array();
  for (const fs::path& in : scene.inputs)
    if (fs::is_regular_file(in, ec) && in != scene.file) inputs.push_back(file_identity(in));
  return {{"scene", fs::absolute(scene.file).lexically_normal().string()},
          {"scene_content", content},
          {"frames", Json::array({range.first, range.last})},
          {"targets", t},
          {"patches", patches},
          {"inputs", inputs},
          {"program", program_identity()}};
}

// Hidden files (temporaries of a killed run) in the targets' subfolders.
void remove_hidden(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (!n.empty() && n[0] == '.') doomed.push_back(e.path());
  }
  for (const fs::path& p : doomed) fs::remove_all(p, ec);
}

bool frame_done(const ResumableDir& dir, const std::string& sub, const Exporter& e, int t) {
  for (const std::string& f : e.frame_files(t))
    if (!dir.has(sub.empty() ? f : sub + "/" + f)) return false;
  return true;
}

}  // namespace

ExportResult export_scene(const Scene& scene, const fs::path& out_dir,
                          const std::vector<std::string>& targets, std::optional<FrameRange> frames,
                          bool resume) {
  const Stopwatch start;
  const FrameRange range = frames.value_or(scene.frames);
  if (range.first < scene.frames.first || range.last > scene.frames.last)
    throw UsageError("--frames: " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                     " is outside the scene's frames " + std::to_string(scene.frames.first) + "-" +
                     std::to_string(scene.frames.last));
  if (targets.empty()) throw UsageError("--to: expected a target (pov, blender, vdb, exr)");
  const fs::path out = out_dir.has_filename() ? out_dir : out_dir.parent_path();
  check_writable_parent(out);

  AuthoredFrames frames_in(scene);
  SurfaceAuthor& sa = frames_in.surface(0);
  std::vector<ExporterPtr> exporters;
  for (const std::string& n : targets) exporters.push_back(make_exporter(n));
  const bool several = exporters.size() > 1;
  // Every exporter checks its settings before the folder exists.
  for (const ExporterPtr& e : exporters)
    e->check(ExportContext{scene, sa.base(), sa.subdivider(), range, fs::path()});

  ResumableDir dir(out, "export", resume_key(scene, range, targets), resume);
  std::vector<ExportContext> ctx;
  for (const ExporterPtr& e : exporters) {
    const fs::path d = several ? dir.dir() / e->name() : dir.dir();
    std::error_code ec;
    fs::create_directories(d, ec);
    if (ec) throw Error(d.string() + ": cannot create (" + ec.message() + ")");
    if (several) remove_hidden(d);
    ctx.push_back(ExportContext{scene, sa.base(), sa.subdivider(), range, d});
  }
  for (std::size_t k = 0; k < exporters.size(); ++k) exporters[k]->begin(ctx[k]);

  ExportResult r;
  // Objects start at the scene's first frame: AuthoredFrames passes through the frames
  // before the range (counted in the progress).
  const bool objects = frames_in.has_objects();
  const int first = objects ? scene.frames.first : range.first;
  Progress progress("export", range.last - first + 1);
  for (int t = range.first; t <= range.last; ++t) {
    bool done = dir.resumed();
    for (const ExporterPtr& e : exporters)
      done = done && frame_done(dir, several ? e->name() : "", *e, t);
    // A resumed frame only places the objects (as `author` and `render` do, on the written
    // mesh when they float).
    frames_in.visit(t, done ? FrameUse::Poses : FrameUse::Surface);
    const std::vector<ObjectPose>& poses = frames_in.poses();
    if (objects || !done)
      for (const ExporterPtr& e : exporters) e->note_poses(t, poses);
    if (!done) {
      const Field foam_map = sa.foam_map();
      const FrameData fd{t, sa.mesh(), sa.shaped(), sa.patch().height, sa.foam(), foam_map, poses};
      for (std::size_t k = 0; k < exporters.size(); ++k) exporters[k]->write_frame(ctx[k], fd);
      ++r.frames_written;
    }
    progress.update(t == range.first ? range.first - first + 1 : 1);
  }
  progress.done();
  for (std::size_t k = 0; k < exporters.size(); ++k) exporters[k]->finish(ctx[k]);
  r.frames = range;
  r.targets = targets;
  r.vertices = sa.subdivider().vertex_count();
  r.triangles = sa.subdivider().triangle_count();
  r.seconds = start.seconds();
  Json info = {{"format", "watercast-export"},
               {"version", 1},
               {"scene", fs::absolute(scene.file).lexically_normal().string()},
               {"fps", scene.fps},
               {"frames", Json::array({range.first, range.last})},
               {"targets", targets},
               {"layout", several ? "one folder per target" : "this folder"},
               {"vertices", r.vertices},
               {"triangles", r.triangles}};
  write_json_file(dir.dir() / "export.json", info);
  if (several)
    for (const ExportContext& c : ctx) remove_hidden(c.dir);
  dir.commit();
  return r;
}

}  // namespace wc
