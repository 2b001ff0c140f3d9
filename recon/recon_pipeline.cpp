// The reconstruction pipeline of thesis Chapter 3 (Figure 3.1), read as ../shared/docs/method.md:
//   decode -> crop (ROI) or rectify (homography, beyond the thesis) -> luminance in [0,1] ->
//   Gaussian low-pass -> Tsai-Shah SFS per frame (Appendix A) -> clip-wide robust rescale of
//   the raw depths to [0,1] (0.5/99.5 percentiles) -> eq. 3.8 -> optional eq. 3.9 ->
//   velocities and rebuilt heights (eqs. 3.10-3.45) and their error (eq. 3.46) -> foam
//   (Section 4.5) -> patch folder (docs/formats.md), built as a resumable partial folder
//   (core/resume_dir.h; the clip-wide stages are checkpointed before the frames are written).
// The decode stage (through SFS) is recon/recon_decode.cpp; this file does the rest.
// Memory: one decoded colour frame at a time; the clip is kept only as single-channel floats
// (raw then normalised SFS heights, low-passed luminance) plus the 8-bit processed input.
#include "recon/recon_pipeline.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <system_error>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/image_io_png.h"
#include "core/parallel.h"
#include "core/paths.h"
#include "core/progress.h"
#include "core/resume_dir.h"
#include "recon/normalise_heights.h"
#include "recon/recon_checkpoint.h"
#include "recon/recon_decode.h"
#include "recon/video_reader.h"

namespace wc {

namespace fs = std::filesystem;

namespace {

// A float parameter as the number it was written as (0.001, not 0.0010000000474974513).
double tidy(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", double(v));
  return std::strtod(buf, nullptr);
}

// Gives the pages of freed memory (the field pool's kept buffers and the heap's) back to the
// system. The clip's fields are large and interleaved with per-frame temporaries, so the
// allocators keep many freed holes that would otherwise count towards the peak resident
// memory of the next stage.
void release_free_memory() {
  release_field_memory();
#ifdef __GLIBC__
  ::malloc_trim(0);
#endif
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void write_grey_png(const fs::path& path, const std::vector<std::uint8_t>& bytes, int w, int h) {
  // zlib level 1, Huffman coding only (core/image_io_png.h): the cheapest of what was measured.
  write_png_file(path, w, h, 1, 8, bytes.data(), PngWriteOptions{1, true});
}

HeightRange normalise_clip(std::vector<Field>& heights, const ReconOptions& opt) {
  const HeightRange r = robust_range(heights, opt.range_lo_percent, opt.range_hi_percent);
  for (Field& h : heights) {
    rescale_to_unit(h, r);
    remove_frame_mean(h);  // eq. 3.8
  }
  if (opt.temporal_mean) remove_temporal_mean(heights);  // eq. 3.9
  return r;
}

Field load_foam_mask(const ReconOptions& opt, int w, int h) {
  if (opt.foam_mask.empty()) return Field();
  Field m = read_grey_image(opt.foam_mask);
  if (m.width() != w || m.height() != h)
    throw UsageError("--foam-mask: " + opt.foam_mask.string() + " is " +
                     size_text(m.width(), m.height()) + ", the patch is " + size_text(w, h) +
                     " (draw it over the processed first frame, input.0001.png)");
  return m;
}

ClipVelocity velocities(const DecodedClip& clip, ReconMethod method, const ReconOptions& opt,
                        const std::string& title) {
  Progress bar(title, int(clip.heights.size()));
  ClipVelocity v =
      reconstruct_velocities(clip.heights, clip.brightness, method,
                             flow_params_for(method, opt.flow), [&](int) { bar.update(1); });
  bar.done();
  const std::size_t n = clip.heights.size();
  if (v.height.size() != n || v.u.size() != n || v.v.size() != n || v.ed.size() != n)
    throw Error("internal: " + recon_method_name(method) + " returned " +
                std::to_string(v.height.size()) + " frames for " + std::to_string(n));
  return v;
}

void check_finite(const Field& f, const char* channel, int t) {
  const auto bad = first_non_finite(f);
  if (bad >= 0)
    throw Error("frame " + std::to_string(t) + ": channel " + channel +
                " has a non-finite value at pixel (" + std::to_string(bad % f.width()) + "," +
                std::to_string(bad / f.width()) + ")");
}

double mean_speed(const Field& u, const Field& v) {
  double s = 0;
  // sqrt of the squares in double: the values are pixels per frame, far from overflow, and
  // std::hypot's care for it cost ~3 % of the write stage.
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double a = u.data()[i], b = v.data()[i];
    s += std::sqrt(a * a + b * b);
  }
  return u.size() ? s / double(u.size()) : 0.0;
}

std::string input_name(int t) {
  return expand_frame_pattern("input.####.png", t);
}

// Foam and the frame EXRs, several frames at once (each EXR is compressed on one thread).
// Frees the clip's fields as they are written. A frame whose files a resumed run already
// has (the PNG is written first, the EXR last) is skipped. Returns the mean speed over the
// clip.
double write_frames(ReconCheckpoint& st, const ReconOptions& opt, const Field& mask,
                    const ResumableDir& out) {
  const int n = st.frames();
  const int w = st.width, h = st.height;
  std::vector<double> speed(std::size_t(n), 0.0);
  Progress bar("recon: write", n);
  parallel_for(
      0, n,
      [&](int i0, int i1) {
        for (int i = i0; i < i1; ++i) {
          const std::size_t k = std::size_t(i);
          PatchFrame f;
          f.height = std::move(st.rebuilt[k]);
          f.sfs = std::move(st.sfs[k]);
          f.u = std::move(st.u[k]);
          f.v = std::move(st.v[k]);
          speed[k] = mean_speed(f.u, f.v);
          const fs::path exr = patch_frame_path(out.dir(), i + 1);
          if (out.resumed() && out.has(exr.filename().string()) &&
              (!opt.write_inputs || out.has(input_name(i + 1)))) {
            st.input[k] = {};
            bar.update(1);
            continue;
          }
          f.foam = extract_foam(from_grey_bytes(st.input[k], w, h), opt.foam, mask);
          const std::initializer_list<std::pair<const Field*, const char*>> channels = {
              {&f.height, "height"},
              {&f.sfs, "sfs"},
              {&f.u, "vel.u"},
              {&f.v, "vel.v"},
              {&f.foam, "foam"}};
          for (const auto& [c, name] : channels) {
            if (c->width() != w || c->height() != h)
              throw Error("internal: frame " + std::to_string(i + 1) + " channel " + name + " is " +
                          size_text(c->width(), c->height()));
            check_finite(*c, name, i + 1);
          }
          if (opt.write_inputs) {
            AtomicFile png(out.dir() / input_name(i + 1));
            write_grey_png(png.temp(), st.input[k], w, h);
            png.commit();
          }
          write_patch_frame(exr, f, opt.frame_compression);
          st.input[k] = {};
          bar.update(1);
        }
      },
      1);
  bar.done();
  double s = 0;
  for (double v : speed) s += v / n;
  return s;
}

Json source_json(const ReconOptions& opt, const VideoReader& video, const FrameRange& r) {
  Json s = Json::object();
  s["video"] = opt.video.string();
  s["video_size"] = {video.info().width, video.info().height};
  s["video_frames"] = video.info().reported_frames;
  s["frames"] = {r.first, r.last};
  s["roi"] = opt.roi ? Json{opt.roi->x, opt.roi->y, opt.roi->w, opt.roi->h} : Json();
  if (opt.rectify) {
    Json pts = Json::array();
    for (const Point2& p : opt.rectify->quad) pts.push_back({p.x, p.y});
    s["rectify"] = {{"points", pts}, {"size", {opt.rectify->width, opt.rectify->height}}};
  } else {
    s["rectify"] = Json();
  }
  return s;
}

Json parameters_json(const ReconOptions& opt, const HeightRange& range) {
  const MassFlowParams f = flow_params_for(opt.method, opt.flow);
  Json p = Json::object();
  p["sigma"] = tidy(opt.sigma);
  p["sfs_iterations"] = opt.sfs.iterations;
  p["light"] = {tidy(opt.sfs.sx), tidy(opt.sfs.sy), tidy(opt.sfs.sz)};
  p["height_percentiles"] = {opt.range_lo_percent, opt.range_hi_percent};
  p["raw_depth_range"] = {range.lo, range.hi};
  p["temporal_mean"] = opt.temporal_mean;
  p["alpha"] = tidy(f.alpha);
  p["beta"] = tidy(f.beta);
  p["epsilon"] = tidy(f.epsilon);
  p["max_iterations"] = f.max_iterations;
  p["base_depth"] = tidy(f.base_depth);
  p["min_depth"] = tidy(f.min_depth);
  p["brightness_term"] = f.brightness;
  p["advection"] = f.advection;
  p["solver"] = f.solver == FlowSolverKind::Jacobi ? "jacobi" : "fast";
  p["foam_threshold"] = tidy(opt.foam.threshold);
  p["foam_mask"] = opt.foam_mask.empty() ? Json() : Json(opt.foam_mask.string());
  p["frame_compression"] = exr_compression_name(opt.frame_compression);
  return p;
}

Json timings_json(const ReconTimings& t) {
  return {{"decode", t.decode},     {"sfs", t.sfs},         {"normalise", t.normalise},
          {"velocity", t.velocity}, {"compare", t.compare}, {"checkpoint", t.checkpoint},
          {"write", t.write},       {"total", t.total}};
}

// Decode + SFS, the clip-wide normalisation, the velocities and --compare: everything the
// write stage needs, as the checkpoint a resumed run reads back.
ReconCheckpoint clip_stages(VideoReader& video, const FrameGeometry& geo, const ReconOptions& opt,
                            const std::string& name, ReconTimings& tm) {
  DecodedClip clip = decode_clip(video, geo, opt, tm);
  release_free_memory();

  Stopwatch t;
  const HeightRange range = normalise_clip(clip.heights, opt);
  tm.normalise = t.seconds();

  t.restart();
  ClipVelocity vel = velocities(clip, opt.method, opt, "recon: velocity (" + name + ")");
  tm.velocity = t.seconds();

  ReconCheckpoint st;
  st.meta["ed_per_frame_by_method"] = Json();
  if (opt.compare) {
    t.restart();
    Json by_method = Json::object();
    by_method[name] = vel.ed;
    for (ReconMethod m : {ReconMethod::Basic, ReconMethod::Advection, ReconMethod::Multilayer}) {
      if (m == opt.method) continue;
      const std::string other = recon_method_name(m);
      by_method[other] = velocities(clip, m, opt, "recon: compare (" + other + ")").ed;
    }
    st.meta["ed_per_frame_by_method"] = by_method;
    tm.compare = t.seconds();
  }
  clip.brightness = {};  // the flow is done; free before writing
  release_free_memory();

  st.width = geo.width;
  st.height = geo.height;
  st.sfs = std::move(clip.heights);
  st.input = std::move(clip.input);
  st.rebuilt = std::move(vel.height);
  st.u = std::move(vel.u);
  st.v = std::move(vel.v);
  st.ed = std::move(vel.ed);
  st.meta["frames"] = {clip.range.first, clip.range.last};
  st.meta["raw_depth_range"] = {range.lo, range.hi};
  st.meta["velocity"] = vel.stats;
  return st;
}

}  // namespace

MassFlowParams flow_params_for(ReconMethod method, MassFlowParams p) {
  switch (method) {
    case ReconMethod::Advection:
    case ReconMethod::Multilayer:
    case ReconMethod::MultilayerSum:
      p.brightness = false;
      p.advection = true;
      break;
    case ReconMethod::Basic:
    case ReconMethod::HornSchunck:
    case ReconMethod::Nakajima:
      p.brightness = true;
      p.advection = false;
      break;
  }
  return p;
}

void check_recon_options(const ReconOptions& o) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (o.video.empty()) throw UsageError("VIDEO: no video given");
  if (o.output.empty()) throw UsageError("-o: no output patch folder given");
  check_output_spares_input(o.output, o.video);
  if (!o.foam_mask.empty()) check_output_spares_input(o.output, o.foam_mask);
  if (o.roi && o.rectify)
    throw UsageError(
        "--rectify: cannot be combined with --roi (the quad already selects the region; give "
        "its points in full-frame coordinates)");
  if (o.frames && o.frames->count() < 2)
    throw UsageError("--frames: " + std::to_string(o.frames->first) +
                     " is a single frame; recon needs at least 2");
  if (!finite(o.sigma) || o.sigma < 0 || o.sigma > 50)
    throw UsageError("--sigma: " + number_text(o.sigma) + " is not in 0..50");
  if (o.sfs.iterations < 1 || o.sfs.iterations > 100000)
    throw UsageError("--sfs-iterations: " + std::to_string(o.sfs.iterations) +
                     " is not in 1..100000");
  if (!finite(o.sfs.sx) || !finite(o.sfs.sy) || !finite(o.sfs.sz) || o.sfs.sz == 0)
    throw UsageError("--light: Sx, Sy, Sz must be finite and Sz non-zero (ps = Sx/Sz)");
  if (!finite(o.foam.threshold) || o.foam.threshold < 0 || o.foam.threshold >= 1)
    throw UsageError("--foam-threshold: " + number_text(o.foam.threshold) + " is not in [0,1)");
  const MassFlowParams& f = o.flow;
  if (!finite(f.alpha) || f.alpha <= 0) throw UsageError("--alpha: must be positive");
  if (!finite(f.beta) || f.beta < 0) throw UsageError("--beta: must be 0 or more");
  if (!finite(f.epsilon) || f.epsilon <= 0) throw UsageError("--epsilon: must be positive");
  if (f.max_iterations < 1) throw UsageError("--max-iterations: must be at least 1");
  if (!finite(f.base_depth) || f.base_depth <= 0)
    throw UsageError("--base-depth: must be positive");
  if (!(o.range_lo_percent >= 0 && o.range_lo_percent < o.range_hi_percent &&
        o.range_hi_percent <= 100))
    throw UsageError("height percentiles must satisfy 0 <= lo < hi <= 100");
}

ReconReport run_recon(const ReconOptions& opt) {
  const Stopwatch t0;
  check_recon_options(opt);
  check_writable_parent(opt.output);
  ReconReport rep;
  ReconTimings& tm = rep.timings;

  VideoReader video(opt.video);
  const FrameGeometry geo = make_geometry(opt, video);
  const Field mask = load_foam_mask(opt, geo.width, geo.height);
  ResumableDir out(opt.output, "recon", recon_resume_key(opt), opt.resume);
  const std::string name = recon_method_name(opt.method);

  // The clip-wide stages, or their checkpoint from an interrupted run.
  ReconCheckpoint st;
  double earlier = 0;  // seconds the interrupted run spent up to its checkpoint
  if (out.resumed() && read_recon_checkpoint(out.state_path("clip"), st) && st.width == geo.width &&
      st.height == geo.height && restore_recon_timings(st.meta, tm)) {
    earlier = tm.total;
  } else {
    st = clip_stages(video, geo, opt, name, tm);
    tm.total = t0.seconds();
    st.meta["stage_seconds"] = timings_json(tm);
    const Stopwatch tc;
    write_recon_checkpoint(out.state_path("clip"), st);
    tm.checkpoint = tc.seconds();
  }
  const int n = st.frames();
  const FrameRange range{st.meta.at("frames").at(0).get<int>(),
                         st.meta.at("frames").at(1).get<int>()};
  const HeightRange hr{st.meta.at("raw_depth_range").at(0).get<float>(),
                       st.meta.at("raw_depth_range").at(1).get<float>()};

  PatchInfo& info = rep.info;
  if (!st.meta.at("ed_per_frame_by_method").is_null())
    info.extra_metrics["ed_per_frame_by_method"] = st.meta.at("ed_per_frame_by_method");
  info.ed_per_frame = st.ed;
  info.extra_metrics["velocity"] = st.meta.at("velocity");

  Stopwatch t;
  const double speed = write_frames(st, opt, mask, out);
  tm.write = t.seconds();

  info.width = geo.width;
  info.height = geo.height;
  info.frames = n;
  info.fps = video.info().fps > 0 ? video.info().fps : 25.0;
  info.source = source_json(opt, video, range);
  info.method = name;
  info.parameters = parameters_json(opt, hr);
  info.extra_metrics["mean_speed"] = speed;
  tm.total = earlier + t0.seconds();
  info.extra_metrics["stage_seconds"] = timings_json(tm);
  info.seconds = tm.total;
  write_json_file(out.dir() / "patch.json", patch_info_to_json(info));
  out.commit();
  st = ReconCheckpoint();
  release_free_memory();
  return rep;
}

}  // namespace wc
