// The authoring frame loop (see author_run.h).
#include "author/author_run.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

#include "author/compact_frames.h"
#include "author/foam_layer.h"
#include "author/loop.h"
#include "author/objects.h"
#include "author/ply_writer.h"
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

SurfaceAuthor::SurfaceAuthor(const Scene& scene) : scene_(scene) {
  const PatchSource& src = *scene.surface.source;
  base_ = make_base_grid(scene.surface.base, src.width(), src.height(),
                         scene.file.string() + ": surface.base");
  sub_ = std::make_unique<SurfaceSubdivider>(base_, scene.surface.subdivision);
  sub_->prepare(mesh_);
}

const PatchFrame& SurfaceAuthor::load(int t) {
  frame_ = &scene_.surface.source->frame_view(t, scratch_);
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
  composite_foam(scene_.surface, t_, *frame_, layer_scratch_, foam_);
  shape_frame(base_, frame_->height, frame_->u, frame_->v, foam_, scene_.surface.shape, shaped_);
  if (subdivide) sub_->evaluate(shaped_, mesh_);
}

void SurfaceAuthor::swap_mesh(Mesh& other) {
  if (other.vertex_count() != sub_->vertex_count() ||
      other.triangles.size() != sub_->triangle_count())
    throw Error("internal: SurfaceAuthor::swap_mesh with a mesh not prepared for this surface");
  std::swap(mesh_, other);
}

Field SurfaceAuthor::foam_map() const {
  const int fw = scene_.surface.foam_width, fh = scene_.surface.foam_height;
  if (fw == 0 || (fw == foam_.width() && fh == foam_.height())) return foam_;
  const int W = foam_.width(), H = foam_.height();
  Field out(fw, fh);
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

std::string surface_name(int t, SurfaceFormat f) {
  return surface_frame_file(f, t);
}
std::string foam_name(int t) {
  return expand_frame_pattern("foam.####.exr", t);
}

// What the output depends on, for --resume and for merging frames into an existing output
// (core/resume_dir.h adds the range): the scene file's bytes, the named patch folders'
// patch.json and the program.
Json resume_key(const Scene& scene, SurfaceFormat format) {
  Json patches = Json::object();
  for (const auto& [name, src] : scene.sources)
    if (const auto* disk = dynamic_cast<const DiskPatchSource*>(src.get()))
      patches[name] = text_hash(patch_info_to_json(disk->info()).dump());
  // A scene parsed from JSON in memory (tests) has no file to hash.
  std::error_code ec;
  const Json content = fs::is_regular_file(scene.file, ec) ? Json(file_hash(scene.file)) : Json();
  return {{"scene", fs::absolute(scene.file).lexically_normal().string()},
          {"scene_content", content},
          {"patches", patches},
          {"surface_format", surface_format_name(format)},
          {"program", program_identity()}};
}

// Writes one frame's PLY and foam EXR on a second thread while the next frame is computed.
class FrameWriter {
 public:
  FrameWriter(const SurfaceSubdivider& sub, fs::path dir, SurfaceFormat format)
      : dir_(std::move(dir)), files_(dir_, format, prepared(sub, mesh_)) {}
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
        AtomicFile foam(dir_ / foam_name(t));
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
  SurfaceAuthor sa(scene);
  ObjectSimulator sim(scene.objects, sa.base(), scene.surface.shape,
                      scene.file.string() + ": objects");
  ObjectTrack track(scene.objects);
  ResumableDir dir(
      out, "author", resume_key(scene, format), resume,
      FrameFiles{range, [format](int t) {
                   return std::vector<std::string>{foam_name(t), surface_name(t, format)};
                 }});
  print_kept_frames(dir, range);
  // Every frame the folder will hold (the range and the existing output's frames kept).
  const std::vector<int> held = dir.output_frames();
  const FrameRange span{held.front(), held.back()};
  FrameWriter writer(sa.subdivider(), dir.dir(), format);
  // Objects start at the scene's first frame, so frames before the range are still advected,
  // and objects.json covers every frame the folder holds.
  const bool objects = sim.size() > 0;
  const int first = objects ? scene.frames.first : range.first;
  const int last = objects ? span.last : range.last;
  Progress progress("author", last - first + 1);
  for (int t = first; t <= last; ++t) {
    // A frame an interrupted run completed is not written again; its object poses are
    // (objects.json is recomputed whole: the motion is deterministic).
    const bool done = !range.contains(t) ||
                      (dir.resumed() && dir.has(surface_name(t, format)) && dir.has(foam_name(t)));
    if (done && !objects) {
      progress.update();
      continue;
    }
    const PatchFrame& f = sa.load(t);
    sim.update_bend(f.u, f.v);
    if (t >= span.first && (range.contains(t) || objects)) {
      // Floating objects sit on the written (subdivided) mesh, so a resumed or kept frame
      // with floating objects is subdivided again (but not written).
      const bool on_mesh = sim.has_floating();
      sa.build(!done || on_mesh);
      track.add(t, on_mesh ? sim.poses(sa.shaped(), sa.mesh()) : sim.poses(sa.shaped()));
      if (!done) writer.submit(t, sa, sa.foam_map());
    }
    sim.advance(f.u, f.v);
    progress.update();
  }
  writer.wait();
  progress.done();
  AuthorResult r;
  r.frames = range;
  r.vertices = sa.subdivider().vertex_count();
  r.triangles = sa.subdivider().triangle_count();
  write_json_file(dir.dir() / "objects.json", track.to_json(scene.fps, span.first, span.last));
  r.seconds = start.seconds();
  const BaseKind k = scene.surface.base.kind;
  const char* kind = k == BaseKind::Rectangle ? "rectangle"
                     : k == BaseKind::Strip   ? "strip"
                     : k == BaseKind::Disc    ? "disc"
                                              : "ring";
  // The grid's foam is the surface source's size (also when a resumed run built no frame).
  const PatchSource& src = *scene.surface.source;
  Json info = {
      {"format", "watercast-authored"},
      {"version", 1},
      {"scene", fs::absolute(scene.file).lexically_normal().string()},
      {"fps", scene.fps},
      {"frames", Json::array({span.first, span.last})},
      {"frames_present", frame_runs_json(held)},
      {"surface",
       {{"files", surface_frame_pattern(format)},
        {"format", surface_format_name(format)},
        {"grid", Json::array({sa.base().width, sa.base().height})},
        {"base", kind},
        {"closed_around", sa.base().wrap_x},
        {"subdivision", scene.surface.subdivision},
        {"vertices", r.vertices},
        {"triangles", r.triangles}}},
      {"foam",
       {{"files", "foam.####.exr"},
        {"channel", "foam"},
        {"size",
         Json::array({scene.surface.foam_width ? scene.surface.foam_width : src.width(),
                      scene.surface.foam_height ? scene.surface.foam_height : src.height()})}}},
      {"objects", {{"file", "objects.json"}, {"count", scene.objects.size()}}},
      {"seconds", r.seconds}};
  if (format == SurfaceFormat::Compact) info["surface"]["topology"] = topology_file();
  info["loops"] = loops_json(scene);
  write_json_file(dir.dir() / "author.json", info);
  dir.commit();
  return r;
}

}  // namespace wc
