// The export frame loop (see export_run.h).
#include "export/export_run.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <system_error>

#include "author/authored_frames.h"
#include "author/objects.h"
#include "author/set_pieces.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/owned_files.h"
#include "core/patch_source.h"
#include "core/progress.h"
#include "core/resume_dir.h"
#include "core/text_file.h"
#include "export/export_readme.h"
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

// What the output depends on, for --resume and for merging frames into an existing export
// (as author's, author/resume_key.h, plus the targets; core/resume_dir.h adds the range for
// --resume): every input the scene reads (each patch folder a source opens, named or inline,
// by input_identity: every file in it; object models; the HDRI).
Json resume_key(const Scene& scene, const std::vector<std::string>& t) {
  std::error_code ec;
  const Json content = fs::is_regular_file(scene.file, ec) ? Json(file_hash(scene.file)) : Json();
  Json inputs = Json::array();
  for (const fs::path& in : scene.inputs)
    if (in != scene.file) inputs.push_back(input_identity(in));
  return {{"scene", fs::absolute(scene.file).lexically_normal().string()},
          {"scene_content", content},
          {"targets", t},
          {"inputs", inputs},
          {"program", program_identity()}};
}

bool frame_done(const ResumableDir& dir, const Exporter& e, int t) {
  for (const std::string& f : e.frame_files(t))
    if (!dir.has(f)) return false;
  return true;
}

// The files of frame t, every target's and surface's (in the one output folder).
std::vector<std::string> frame_files(const std::vector<std::vector<ExporterPtr>>& ex, int t) {
  std::vector<std::string> out;
  for (const auto& list : ex)
    for (const ExporterPtr& e : list)
      for (const std::string& f : e->frame_files(t)) out.push_back(f);
  return out;
}

// Every target writes into the same folder: two exporters naming the same file would
// overwrite each other (a programming error, caught by every export of those targets).
void check_distinct(std::vector<std::string> files) {
  std::sort(files.begin(), files.end());
  const auto twice = std::adjacent_find(files.begin(), files.end());
  if (twice != files.end())
    throw Error("export: two targets name the same file " + *twice +
                " (docs/export.md \"Layout\")");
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
  const std::size_t n = frames_in.surface_count();
  // One exporter per target and surface (exporter.h): ex[k][e] is target e of surface k.
  std::vector<std::vector<ExporterPtr>> ex(n);
  for (auto& list : ex)
    for (const std::string& name : targets) list.push_back(make_exporter(name));
  const std::size_t m = targets.size();
  auto context = [&](std::size_t k, const fs::path& d) {
    const SurfaceAuthor& sa = frames_in.surface(k);
    return ExportContext{scene, sa.base(), sa.subdivider(), range, d, k};
  };
  // Every exporter checks its settings before the folder exists and names its frames' files.
  for (std::size_t k = 0; k < n; ++k)
    for (const ExporterPtr& e : ex[k]) {
      e->check(context(k, fs::path()));
      e->configure(context(k, fs::path()));
    }

  // Onto an existing export of the same scene and targets the frames outside the range are
  // kept (core/resume_dir.h): a render farm writes frames in pieces.
  const std::vector<std::string> named = frame_files(ex, range.first);
  check_distinct(named);
  ResumableDir dir(out, "export", resume_key(scene, targets), resume,
                   FrameFiles{range, [&ex](int t) { return frame_files(ex, t); }});
  if (dir.resumed()) std::printf("%s\n", resume_summary(range, dir.resumed_frames()).c_str());
  if (!dir.kept_frames().empty()) std::printf("%s\n", dir.kept_line().c_str());
  std::fflush(stdout);
  const std::vector<int> held = dir.output_frames();
  const FrameRange span{held.front(), held.back()};
  // The set pieces once, for every target, as `author` writes them (the same bytes).
  const bool set_pieces = has_set_pieces(scene);
  if (set_pieces) write_set_obj(make_set_pieces(scene), dir.dir());
  std::vector<std::vector<ExportContext>> ctx(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t e = 0; e < m; ++e) {
      ctx[k].push_back(context(k, dir.dir()));
      ctx[k][e].present = held;
      if (set_pieces) ctx[k][e].set_obj = "set.obj";
      ex[k][e]->begin(ctx[k][e]);
    }
  // The merge above used the names configure() gave: an exporter that names its files only in
  // begin() would lose the kept frames (a programming error, caught by every export).
  if (frame_files(ex, range.first) != named)
    throw Error("export: an exporter named its frame files in begin(), not configure()");

  ExportResult r;
  // Objects start at the scene's first frame: AuthoredFrames passes through the frames
  // before the ones visited (counted in the progress); the files that gather the poses
  // (blender.json) cover every frame the folder holds, so with objects the frames kept from
  // an existing export are visited (posed) too.
  const bool objects = frames_in.has_objects();
  const int first = objects ? scene.frames.first : range.first;
  const int from = objects ? span.first : range.first;
  const int last = objects ? span.last : range.last;
  Progress progress("export", last - first + 1);
  std::vector<FrameUse> uses(n);
  for (int t = from; t <= last; ++t) {
    // A surface's frame kept from an existing export or completed by an interrupted run only
    // places the objects (as `author` and `render` do, on the written mesh when they float).
    bool all_done = true;
    for (std::size_t k = 0; k < n; ++k) {
      bool done = !range.contains(t) || dir.resumed();
      for (std::size_t e = 0; e < m && range.contains(t); ++e)
        done = done && frame_done(dir, *ex[k][e], t);
      uses[k] = done ? FrameUse::Poses : FrameUse::Surface;
      all_done = all_done && done;
    }
    frames_in.visit(t, uses);
    const std::vector<ObjectPose>& poses = frames_in.poses();
    if (objects || !all_done)
      for (const ExporterPtr& e : ex[0]) e->note_poses(t, poses);
    for (std::size_t k = 0; k < n; ++k) {
      if (uses[k] != FrameUse::Surface) continue;
      const SurfaceAuthor& sa = frames_in.surface(k);
      const Field foam_map = sa.foam_map();
      const FrameData fd{t, sa.mesh(), sa.shaped(), sa.patch().height, sa.foam(), foam_map, poses};
      for (std::size_t e = 0; e < m; ++e) ex[k][e]->write_frame(ctx[k][e], fd);
    }
    if (!all_done) ++r.frames_written;
    progress.update(t == from ? from - first + 1 : 1);
  }
  progress.done();
  dir.link_kept();  // finish() reads every frame the folder holds (blender's water.pc2)
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t e = 0; e < m; ++e) ex[k][e]->finish(ctx[k][e]);
  std::vector<std::string> sections;
  for (std::size_t e = 0; e < m; ++e) sections.push_back(ex[0][e]->readme(ctx[0][e]));
  write_text_file(dir.dir() / "README.md",
                  export_readme(scene, span, targets, sections, set_pieces));
  r.frames = range;
  r.targets = targets;
  for (std::size_t k = 0; k < n; ++k) {
    r.vertices += frames_in.surface(k).subdivider().vertex_count();
    r.triangles += frames_in.surface(k).subdivider().triangle_count();
  }
  r.seconds = start.seconds();
  Json info = {{"format", "watercast-export"},
               {"version", 1},
               {"scene", fs::absolute(scene.file).lexically_normal().string()},
               {"fps", scene.fps},
               {"frames", Json::array({span.first, span.last})},
               {"frames_present", frame_runs_json(held)},
               {"targets", targets},
               {"layout", "one folder"},  // every target's files in this folder
               {"vertices", r.vertices},
               {"triangles", r.triangles}};
  if (n > 1) {  // the names in each surface's file names
    Json names = Json::array();
    for (std::size_t k = 0; k < n; ++k) names.push_back(scene.surface_at(k).name);
    info["surfaces"] = names;
  }
  if (set_pieces) info["set"] = {{"file", "set.obj"}, {"material_file", "set.mtl"}};
  write_json_file(dir.dir() / "export.json", info);
  dir.commit();
  return r;
}

void check_export(const Scene& scene, const fs::path& out_dir,
                  const std::vector<std::string>& targets) {
  if (targets.empty()) throw UsageError("--to: expected a target (pov, blender, vdb, exr)");
  const fs::path out = out_dir.has_filename() ? out_dir : out_dir.parent_path();
  check_writable_parent(out);
  check_replaceable(out);  // nothing in it that watercast did not write (core/owned_files.h)
  AuthoredFrames frames_in(scene);
  for (std::size_t k = 0; k < frames_in.surface_count(); ++k)
    for (const std::string& name : targets) {
      const SurfaceAuthor& sa = frames_in.surface(k);
      const ExporterPtr e = make_exporter(name);
      const ExportContext c{scene, sa.base(), sa.subdivider(), scene.frames, fs::path(), k};
      e->check(c);
      e->configure(c);
    }
}

Json export_resume_key(const Scene& scene, const std::vector<std::string>& targets) {
  return resume_key(scene, targets);
}

}  // namespace wc
