// The authoring frame loop (see author_run.h).
#include "author/author_run.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

#include "author/authored_frames.h"
#include "author/compact_frames.h"
#include "author/foam_layer.h"
#include "author/loop.h"
#include "author/objects.h"
#include "author/ply_writer.h"
#include "author/resume_key.h"
#include "author/surface_files.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "core/frame_range.h"
#include "core/parallel.h"
#include "core/patch_source.h"
#include "core/progress.h"
#include "core/resume_dir.h"

namespace wc {

namespace fs = std::filesystem;

SurfaceAuthor::SurfaceAuthor(const Scene& scene, const SurfaceSettings& surface)
    : surface_(surface) {
  const PatchSource& src = *surface.source;
  base_ = make_base_grid(surface.base, src.width(), src.height(),
                         scene.file.string() + ": " + surface.field + ".base");
  sub_ = std::make_unique<SurfaceSubdivider>(base_, surface.subdivision);
  sub_->prepare(mesh_);
}

const PatchFrame& SurfaceAuthor::load(int t) {
  frame_ = &surface_.source->frame_view(t, scratch_);
  t_ = t;
  return *frame_;
}

namespace {

// Section 4.5: foam layers over the patch's own foam, "over" compositing: f += o·l·(1 - f),
// each layer tiled and looped to the grid's size and frames (author/foam_layer.h; a layer of
// another size, from a scene built in code, is sampled at the same relative position).
void composite_foam(const SurfaceSettings& s, int t, const PatchFrame& frame, PatchFrame& scratch,
                    Field& out) {
  const int W = frame.width(), H = frame.rows();
  if (out.width() != W || out.height() != H) out = Field(W, H);
  if (s.patch_foam)
    std::copy(frame.foam.data(), frame.foam.data() + frame.foam.size(), out.data());
  else
    out.fill(0.0f);
  for (const FoamLayer& layer : s.foam_layers) {
    const Field& lf = layer.source->frame_view(foam_layer_frame(*layer.source, t), scratch).foam;
    const float o = float(layer.opacity);
    const float kx = W > 1 ? float(lf.width() - 1) / (W - 1) : 0.0f;
    const float ky = H > 1 ? float(lf.height() - 1) / (H - 1) : 0.0f;
    const bool same = lf.same_size(out);
    parallel_for(0, H, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < W; ++x) {
          const float l = same ? lf(x, y) : lf.sample(x * kx, y * ky);
          float& f = out(x, y);
          f = std::clamp(f + o * std::clamp(l, 0.0f, 1.0f) * (1 - f), 0.0f, 1.0f);
        }
    });
  }
}

}  // namespace

void SurfaceAuthor::build(bool subdivide) {
  if (!frame_) throw Error("internal: SurfaceAuthor::build before load");
  composite_foam(surface_, t_, *frame_, layer_scratch_, foam_);
  shape_frame(base_, frame_->height, frame_->u, frame_->v, foam_, surface_.shape, shaped_);
  if (subdivide) sub_->evaluate(shaped_, mesh_);
}

void SurfaceAuthor::swap_mesh(Mesh& other) {
  if (other.vertex_count() != sub_->vertex_count() ||
      other.triangles.size() != sub_->triangle_count())
    throw Error("internal: SurfaceAuthor::swap_mesh with a mesh not prepared for this surface");
  std::swap(mesh_, other);
}

Field SurfaceAuthor::foam_map() const {
  Field out;
  const Field& f = foam_map(out);
  return &f == &out ? out : foam_;
}

const Field& SurfaceAuthor::foam_map(Field& storage) const {
  const int fw = surface_.foam_width, fh = surface_.foam_height;
  if (fw == 0 || (fw == foam_.width() && fh == foam_.height())) return foam_;
  const int W = foam_.width(), H = foam_.height();
  if (storage.width() != fw || storage.height() != fh) storage = Field(fw, fh);
  Field& out = storage;
  const bool wrap = base_.wrap_x;
  parallel_for(0, fh, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j) {
      const float y = fh > 1 ? float(j) * (H - 1) / (fh - 1) : 0.0f;
      for (int i = 0; i < fw; ++i) {
        if (!wrap) {
          out(i, j) = foam_.sample(fw > 1 ? float(i) * (W - 1) / (fw - 1) : 0.0f, y);
          continue;
        }
        // Closed surface: s = i/fw -> column s·W, wrapping round.
        const float x = float(i) * W / fw;
        const int x0 = std::min(int(x), W - 1), x1 = (x0 + 1) % W;
        const float a = x - x0;
        out(i, j) = (1 - a) * foam_.sample(float(x0), y) + a * foam_.sample(float(x1), y);
      }
    }
  });
  return out;
}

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

Json frame_runs_json(const std::vector<int>& frames) {
  Json runs = Json::array();
  for (const auto& [a, b] : frame_runs(frames)) runs.push_back(Json::array({a, b}));
  return runs;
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
  info["authored_from"] = authoring_settings(scene);  // render --from checks it
  write_json_file(dir.dir() / "author.json", info);
  dir.commit();
  return r;
}

}  // namespace wc
