// The authoring frame loop (see author_run.h).
#include "author/author_run.h"
#include "author/set_pieces.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

#include "author/authored_frames.h"
#include "author/compact_frames.h"
#include "author/loop.h"
#include "author/objects.h"
#include "author/ply_writer.h"
#include "author/resume_key.h"
#include "author/surface_author.h"
#include "author/surface_files.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "core/frame_range.h"
#include "core/patch_source.h"
#include "core/progress.h"
#include "core/resume_dir.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

// Surface k's files (author/surface_files.h): its mesh in the PLY or compact form
// (author/compact_frames.h), and its foam file of frame t.
std::string surface_stem(const Scene& scene, std::size_t k) {
  return surface_file_stem(scene, k, "surface");
}
std::string surface_name(const Scene& scene, std::size_t k, int t, SurfaceFormat f) {
  return surface_frame_file(f, t, surface_stem(scene, k));
}
std::string foam_name(const Scene& scene, std::size_t k, int t) {
  return expand_frame_pattern(surface_file_pattern(scene, k, "foam.####.exr"), t);
}

// Writes one surface's frame, its mesh (PLY or compact) and foam EXR, on a second thread
// while the next frame is computed.
class FrameWriter {
 public:
  FrameWriter(const SurfaceSubdivider& sub, fs::path dir, const Scene& scene, std::size_t k,
              SurfaceFormat format)
      : dir_(std::move(dir)),
        scene_(scene),
        k_(k),
        files_(dir_, format, prepared(sub, mesh_), surface_stem(scene, k)) {}
  ~FrameWriter() {
    if (thread_.joinable()) thread_.join();
  }
  // Takes frame t's mesh (giving back the buffer of the frame before) and foam map.
  void submit(int t, SurfaceAuthor& sa, Field foam) {
    wait();
    sa.swap_mesh(mesh_);
    foam_ = std::move(foam);
    thread_ = std::thread([this, t] {
      try {
        // Each file is renamed into place when complete; the PLY last, so a frame whose PLY
        // exists is complete (a resumed run checks both).
        AtomicFile foam(dir_ / foam_name(scene_, k_, t));
        write_exr(foam.temp(), {{"foam", &foam_, ChannelType::Float}});
        foam.commit();
        files_.write(t, mesh_);
      } catch (...) {
        error_ = std::current_exception();
      }
    });
  }
  // Waits for the frame in flight; rethrows its error.
  void wait() {
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  static const Mesh& prepared(const SurfaceSubdivider& sub, Mesh& m) {
    sub.prepare(m);
    return m;
  }
  fs::path dir_;
  const Scene& scene_;
  std::size_t k_;
  Mesh mesh_;
  SurfaceFileWriter files_;  // the PLY or compact form (author/compact_frames.h)
  Field foam_;
  std::thread thread_;
  std::exception_ptr error_;
};

// Every named loop source: the source frames it loops, its overlap and seam cost (an
// automatic choice, author/loop_points.h, or the scene's own numbers).
Json loops_json(const Scene& scene) {
  Json loops = Json::array();
  for (const auto& [name, src] : scene.sources)
    if (const LoopChoice* c = chosen_loop_of(*src)) {
      Json l = {{"source", name},
                {"overlap", c->overlap},
                {"source_frames", Json::array({c->start, c->start + c->length - 1})},
                {"frames", c->length - c->overlap},
                {"automatic", c->automatic}};
      if (c->automatic) {  // in median frame-to-frame distances (author/loop_points.h)
        l["seam_cost"] = c->cost;
        l["seam_distance"] = c->distance;
      }
      loops.push_back(std::move(l));
    }
  return loops;
}

const char* base_kind(BaseKind k) {
  return k == BaseKind::Rectangle ? "rectangle"
         : k == BaseKind::Strip   ? "strip"
         : k == BaseKind::Disc    ? "disc"
                                  : "ring";
}

// author.json's description of surface k: its mesh files and its foam files.
Json surface_json(const Scene& scene, std::size_t k, const SurfaceAuthor& sa, SurfaceFormat f) {
  const SurfaceSettings& s = scene.surface_at(k);
  Json j = {{"files", surface_frame_pattern(f, surface_stem(scene, k))},
            {"format", surface_format_name(f)},
            {"grid", Json::array({sa.base().width, sa.base().height})},
            {"base", base_kind(s.base.kind)},
            {"closed_around", sa.base().wrap_x},
            {"subdivision", s.subdivision},
            {"vertices", sa.subdivider().vertex_count()},
            {"triangles", sa.subdivider().triangle_count()}};
  if (f == SurfaceFormat::Compact) j["topology"] = topology_file(surface_stem(scene, k));
  return j;
}
Json foam_json(const Scene& scene, std::size_t k) {
  // The grid's foam is the surface source's size (also when a resumed run built no frame).
  const SurfaceSettings& s = scene.surface_at(k);
  return {{"files", surface_file_pattern(scene, k, "foam.####.exr")},
          {"channel", "foam"},
          {"size", Json::array({s.foam_width ? s.foam_width : s.source->width(),
                                s.foam_height ? s.foam_height : s.source->height()})}};
}

// The one line saying which frames a run keeps: an interrupted run's (--resume) and an
// existing output's (merged, core/resume_dir.h).
void print_kept_frames(const ResumableDir& dir, const FrameRange& range) {
  if (dir.resumed()) std::printf("%s\n", resume_summary(range, dir.resumed_frames()).c_str());
  if (!dir.kept_frames().empty())
    std::printf("%s: kept frames %s of the existing output, writing %s\n", dir.target().c_str(),
                format_frames(dir.kept_frames()).c_str(),
                format_frames(frames_missing(range, {})).c_str());
  std::fflush(stdout);
}

}  // namespace

AuthorResult author_scene(const Scene& scene, const fs::path& out_dir,
                          std::optional<FrameRange> frames, bool resume, SurfaceFormat format) {
  const Stopwatch start;
  FrameRange range = frames.value_or(scene.frames);
  if (range.first < scene.frames.first || range.last > scene.frames.last)
    throw UsageError("--frames: " + std::to_string(range.first) + "-" + std::to_string(range.last) +
                     " is outside the scene's frames " + std::to_string(scene.frames.first) + "-" +
                     std::to_string(scene.frames.last));
  const fs::path out = out_dir.has_filename() ? out_dir : out_dir.parent_path();  // "out/"
  check_writable_parent(out);
  // The set pieces first: a bad entry fails before any frame is made.
  const bool set_pieces = has_set_pieces(scene);
  const std::vector<SetPieceMesh> pieces = make_set_pieces(scene);
  AuthoredFrames frames_in(scene);
  const std::size_t n = frames_in.surface_count();
  ObjectTrack track(scene.objects);
  ResumableDir dir(out, "author", author_resume_key(scene, format), resume,
                   FrameFiles{range, [&scene, n, format](int t) {
                                std::vector<std::string> files;
                                for (std::size_t k = 0; k < n; ++k) {
                                  files.push_back(foam_name(scene, k, t));
                                  files.push_back(surface_name(scene, k, t, format));
                                }
                                return files;
                              }});
  print_kept_frames(dir, range);
  // Every frame the folder will hold (the range and the existing output's frames kept).
  const std::vector<int> held = dir.output_frames();
  const FrameRange span{held.front(), held.back()};
  std::vector<std::unique_ptr<FrameWriter>> writers;
  for (std::size_t k = 0; k < n; ++k)
    writers.push_back(std::make_unique<FrameWriter>(frames_in.surface(k).subdivider(), dir.dir(),
                                                    scene, k, format));
  // Objects start at the scene's first frame: AuthoredFrames passes through the frames before
  // the ones visited (counted in the progress); objects.json covers every frame the folder
  // holds, so with objects the frames kept from an existing output are visited (posed) too.
  const bool objects = frames_in.has_objects();
  const int first = objects ? scene.frames.first : range.first;
  const int from = objects ? span.first : range.first;
  const int last = objects ? span.last : range.last;
  Progress progress("author", last - first + 1);
  std::vector<FrameUse> uses(n);
  for (int t = from; t <= last; ++t) {
    // A surface's frame kept from an existing output or completed by an interrupted run is
    // not written again; the object poses are (objects.json is recomputed whole: the motion
    // is deterministic).
    for (std::size_t k = 0; k < n; ++k)
      uses[k] =
          !range.contains(t) || (dir.resumed() && dir.has(surface_name(scene, k, t, format)) &&
                                 dir.has(foam_name(scene, k, t)))
              ? FrameUse::Poses
              : FrameUse::Surface;
    frames_in.visit(t, uses);
    track.add(t, frames_in.poses());
    for (std::size_t k = 0; k < n; ++k)
      if (uses[k] == FrameUse::Surface)
        writers[k]->submit(t, frames_in.surface(k), frames_in.surface(k).foam_map());
    progress.update(t == from ? from - first + 1 : 1);
  }
  for (auto& w : writers) w->wait();
  progress.done();
  AuthorResult r;
  r.frames = range;
  for (std::size_t k = 0; k < n; ++k) {
    r.vertices += frames_in.surface(k).subdivider().vertex_count();
    r.triangles += frames_in.surface(k).subdivider().triangle_count();
  }
  write_json_file(dir.dir() / "objects.json", track.to_json(scene.fps, span.first, span.last));
  if (set_pieces) write_set_obj(pieces, dir.dir());  // set.obj, set.mtl, set_*.png
  r.seconds = start.seconds();
  // "surface" and "foam" describe the first surface (the only one of a one-surface scene);
  // "surfaces" lists every surface with its name.
  Json surfaces = Json::array();
  for (std::size_t k = 0; k < n; ++k)
    surfaces.push_back({{"name", scene.surface_at(k).name},
                        {"surface", surface_json(scene, k, frames_in.surface(k), format)},
                        {"foam", foam_json(scene, k)}});
  Json info = {{"format", "watercast-authored"},
               {"version", 1},
               {"scene", fs::absolute(scene.file).lexically_normal().string()},
               {"fps", scene.fps},
               {"frames", Json::array({span.first, span.last})},
               {"frames_present", frame_runs_json(held)},
               {"surface", surface_json(scene, 0, frames_in.surface(0), format)},
               {"foam", foam_json(scene, 0)},
               {"surfaces", surfaces},
               {"objects", {{"file", "objects.json"}, {"count", scene.objects.size()}}},
               {"seconds", r.seconds}};
  info["loops"] = loops_json(scene);
  if (set_pieces) info["set"] = {{"file", "set.obj"}, {"material_file", "set.mtl"}};
  info["authored_from"] = authoring_settings(scene);  // render --from checks it
  write_json_file(dir.dir() / "author.json", info);
  dir.commit();
  return r;
}

}  // namespace wc
