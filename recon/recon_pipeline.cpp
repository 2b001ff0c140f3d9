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

#include <tbb/enumerable_thread_specific.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <system_error>
#include <utility>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/image_io_png.h"
#include "core/parallel.h"
#include "core/paths.h"
#include "core/progress.h"
#include "core/resume_dir.h"
#include "recon/frame_spool.h"
#include "recon/level_record.h"
#include "recon/normalise_heights.h"
#include "recon/recon_checkpoint.h"
#include "recon/recon_decode.h"
#include "recon/streaming_normalise.h"
#include "recon/velocity_stream.h"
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
  // Stored (zlib level 0, rows unfiltered): 0.62 ms of CPU a 352x288 frame, write included,
  // against 2.25 ms for level 1 Huffman-only with every row Paeth-filtered (the cheapest
  // compressed form measured; 1.5 ms Sub or Up, 11 % larger). The file is 2.1 times larger
  // (102 against 48 KB), 3 % more of the patch folder, whose EXR frames are 1.8 MB each
  // (docs/recon_pipeline.md "Speed"). The same pixels.
  write_png_file(path, w, h, 1, 8, bytes.data(), PngWriteOptions{0, false, false});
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
  // std::hypot's care for it cost ~3 % of the write stage. The speeds two at a time (SSE2's
  // conversions, products, sum and square root are the scalar ones, lane by lane; GCC keeps
  // std::sqrt scalar for errno), still added to s one by one in pixel order: the same double.
  const float *pu = u.data(), *pv = v.data();
  const std::size_t n = u.size();
  std::size_t i = 0;
#ifdef __SSE2__
  for (; i + 2 <= n; i += 2) {
    const __m128d a = _mm_cvtps_pd(
                      _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pu + i)))),
                  b = _mm_cvtps_pd(
                      _mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pv + i))));
    const __m128d r = _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(a, a), _mm_mul_pd(b, b)));
    s += _mm_cvtsd_f64(r);
    s += _mm_cvtsd_f64(_mm_unpackhi_pd(r, r));
  }
#endif
  for (; i < n; ++i) {
    const double a = pu[i], b = pv[i];
    s += std::sqrt(a * a + b * b);
  }
  return n ? s / double(n) : 0.0;
}

std::string input_name(int t) {
  return expand_frame_pattern("input.####.png", t);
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

// The interrupted run's stage times from its clip checkpoint; false when incomplete.
bool restore_timings(const Json& meta, ReconTimings& t) {
  try {
    const Json& j = meta.at("stage_seconds");
    t.decode = j.at("decode").get<double>();
    t.sfs = j.at("sfs").get<double>();
    t.normalise = j.at("normalise").get<double>();
    t.total = j.at("total").get<double>();
    return true;
  } catch (const Json::exception&) {
    return false;
  }
}

Json timings_json(const ReconTimings& t) {
  return {{"decode", t.decode},     {"sfs", t.sfs},         {"normalise", t.normalise},
          {"velocity", t.velocity}, {"compare", t.compare}, {"checkpoint", t.checkpoint},
          {"write", t.write},       {"total", t.total}};
}

// The spooled per-frame data of the decode pass (recon/frame_spool.h), in the partial folder.
struct ClipSpools {
  FrameSpool depth, input, light;  // raw SFS depths, 8-bit input, low-passed luminance
};

// What the decode pass left: the frames every spool holds completely.
int spooled_frames(const ResumableDir& out, std::size_t px, bool light) {
  int n = std::min(FrameSpool::complete_records(out.state_path("depth"), px * sizeof(float)),
                   FrameSpool::complete_records(out.state_path("input"), px));
  if (light)
    n = std::min(n, FrameSpool::complete_records(out.state_path("light"), px * sizeof(float)));
  return n;
}

// Decode + SFS of every frame into the spools (a resumed run continues after the frames
// spooled), the input PNGs written as each frame is decoded, then the clip-wide
// normalisation: the checkpoint a resumed run reads back.
ClipCheckpoint decode_pass(VideoReader& video, const FrameGeometry& geo, const ReconOptions& opt,
                           const ResumableDir& out, ClipSpools& sp, ReconTimings& tm) {
  const std::size_t px = std::size_t(geo.width) * std::size_t(geo.height);
  const bool light = opt.compare || needs_brightness(opt.method);
  const int have = out.resumed() ? spooled_frames(out, px, light) : 0;
  sp.depth = FrameSpool(out.state_path("depth"), px * sizeof(float), have);
  sp.input = FrameSpool(out.state_path("input"), px, have);
  if (light) sp.light = FrameSpool(out.state_path("light"), px * sizeof(float), have);
  // The first pass of the normalisation's range, gathered as the frames are decoded (each
  // thread its own histogram); the frames an interrupted run spooled are read back for it.
  tbb::enumerable_thread_specific<HighHistogram> high;
  const FrameReader raw = [&](int k, Field& f) {
    if (f.width() != geo.width || f.height() != geo.height) f = Field(geo.width, geo.height);
    sp.depth.read(k, f.data());
  };
  if (have > 0) high.local() = high_histogram(have, raw);
  const auto png = [&](DecodedFrame& f) {
    add_high_histogram(f.depth, high.local());
    if (!opt.write_inputs) return;
    const std::string name = input_name(f.index + 1);
    if (out.resumed() && out.has(name)) return;
    AtomicFile file(out.dir() / name);
    write_grey_png(file.temp(), f.input, geo.width, geo.height);
    file.commit();
  };
  const auto collect = [&](DecodedFrame& f) {
    sp.depth.append(f.depth.data());
    sp.input.append(f.input.data());
    if (light) sp.light.append(f.lowpassed.data());
  };
  const FrameRange range = decode_frames(video, geo, opt, have, png, collect, tm);
  release_free_memory();
  Stopwatch t;
  ClipCheckpoint c;
  c.frames = sp.depth.frames();
  HighHistogram all;
  high.combine_each([&](const HighHistogram& h) { merge_high_histogram(all, h); });
  if (all.empty()) all = high_histogram(0, raw);  // no frame decoded: the empty histogram
  c.norm = streaming_normalisation(c.frames, raw, opt.range_lo_percent, opt.range_hi_percent,
                                   opt.temporal_mean, &all);
  tm.normalise = t.seconds();
  c.meta["frames"] = {range.first, range.last};
  return c;
}

// One patch frame: foam from the input bytes, every channel checked, the EXR written.
void write_frame(const ResumableDir& out, const ReconOptions& opt, const Field& mask, int t,
                 const Field& height, const Field& sfs, const Field& u, const Field& v,
                 const std::vector<std::uint8_t>& input) {
  const int w = sfs.width(), h = sfs.height();
  const Field foam = extract_foam(from_grey_bytes(input, w, h), opt.foam, mask);
  const std::initializer_list<std::pair<const Field*, const char*>> channels = {
      {&height, "height"}, {&sfs, "sfs"}, {&u, "vel.u"}, {&v, "vel.v"}, {&foam, "foam"}};
  for (const auto& [c, name] : channels) {
    if (c->width() != w || c->height() != h)
      throw Error("internal: frame " + std::to_string(t + 1) + " channel " + name + " is " +
                  size_text(c->width(), c->height()));
    check_finite(*c, name, t + 1);
  }
  write_patch_frame(patch_frame_path(out.dir(), t + 1), height, sfs, u, v, foam,
                    opt.frame_compression);
}

// Frame t's patch frame is there from an interrupted run.
bool frame_done(const ResumableDir& out, int t) {
  return out.resumed() && out.has(patch_frame_path(out.dir(), t + 1).filename().string());
}

// Everything after the decode pass: the readers of the spooled frames.
struct ClipFrames {
  const ClipSpools& sp;
  const ClipCheckpoint& clip;
  int width, height;
  void sfs(int t, Field& f) const {  // the raw depths read into f, normalised in place
    if (f.width() != width || f.height() != height) f = Field(width, height);
    sp.depth.read(t, f.data());
    clip.norm.apply(f, t, f);
  }
  void light(int t, Field& f) const {
    if (f.width() != width || f.height() != height) f = Field(width, height);
    sp.light.read(t, f.data());
  }
  std::vector<std::uint8_t> input(int t) const {
    std::vector<std::uint8_t> b(std::size_t(width) * std::size_t(height));
    sp.input.read(t, b.data());
    return b;
  }
  VelocityInput velocity_input() const {
    VelocityInput in;
    in.frames = clip.frames;
    in.sfs = [this](int t, Field& f) { sfs(t, f); };
    in.brightness = [this](int t, Field& f) { light(t, f); };
    return in;
  }
};

// The velocity pass of the patch's method, resumable window by window: the frames of a
// single-level method are written as each window is done; the multi-layer levels go to a
// spool, summed and written once the pyramid's depth is known (write_layered_frames).
struct MainPass {
  FlowCheckpoint fc;
  std::vector<std::pair<int, int>> sizes;
  FrameSpool layers;
  double write_s = 0, checkpoint_s = 0;
};

constexpr int kWindow = 16;  // frame pairs of the velocity stage's window

void velocity_pass(const ClipFrames& cf, const ReconOptions& opt, const Field& mask,
                   const ResumableDir& out, MainPass& mp, const std::string& name) {
  const int T = cf.clip.frames;
  const bool layered =
      opt.method == ReconMethod::Multilayer || opt.method == ReconMethod::MultilayerSum;
  mp.sizes = velocity_levels(opt.method, cf.width, cf.height);
  if (!(out.resumed() && read_flow_checkpoint(out.state_path("flow"), mp.sizes, T, mp.fc))) {
    mp.fc = FlowCheckpoint();
    mp.fc.speed.assign(std::size_t(T), 0.0);
  }
  if (layered)
    mp.layers =
        FrameSpool(out.state_path("layers"), level_record_bytes(mp.sizes), mp.fc.state.next);
  if (mp.fc.state.done()) return;
  VelocitySink sink;
  sink.frames = [&](const std::vector<VelocityFrame>& frames) {
    const Stopwatch t;
    if (layered) {
      // Frames packed and written in parallel (1.6 MB a 352x288 frame's four levels).
      mp.layers.append_parallel(int(frames.size()), [&](int i, char* record) {
        pack_levels(frames[std::size_t(i)], record);
      });
    } else {
      parallel_for(
          0, int(frames.size()),
          [&](int i0, int i1) {
            Field sfs;
            for (int i = i0; i < i1; ++i) {
              const VelocityFrame& f = frames[std::size_t(i)];
              mp.fc.speed[std::size_t(f.t)] = mean_speed(*f.u[0], *f.v[0]);
              if (frame_done(out, f.t)) continue;
              if (!f.sfs) cf.sfs(f.t, sfs);
              write_frame(out, opt, mask, f.t, *f.rebuilt[0], f.sfs ? *f.sfs : sfs, *f.u[0],
                          *f.v[0], cf.input(f.t));
            }
          },
          1);
    }
    mp.write_s += t.seconds();
  };
  sink.checkpoint = [&](const VelocityState&) {
    const Stopwatch t;
    write_flow_checkpoint(out.state_path("flow"), mp.fc);
    mp.checkpoint_s += t.seconds();
  };
  Progress bar("recon: velocity (" + name + ")", T - 1);
  bar.update(std::min(mp.fc.state.next, T - 1));
  stream_velocities(cf.velocity_input(), opt.method, flow_params_for(opt.method, opt.flow),
                    mp.fc.state, sink, kWindow, [&](int) { bar.update(1); });
  bar.done();
}

// The multi-layer frames from the spooled levels: the kept levels summed (combine_levels),
// frames in parallel; a frame an interrupted run wrote is not written again. Returns nothing;
// fills speed.
void write_layered_frames(const ClipFrames& cf, const ReconOptions& opt, const Field& mask,
                          const ResumableDir& out, MainPass& mp, int layers) {
  const int T = cf.clip.frames;
  const LayerVelocity lv =
      opt.method == ReconMethod::MultilayerSum ? LayerVelocity::Sum : LayerVelocity::Transport;
  Progress bar("recon: write", T);
  parallel_for(
      0, T,
      [&](int t0, int t1) {
        std::vector<char> buf(mp.layers.record_bytes());
        LevelFields l;
        Field height, u, v, sfs;
        for (int t = t0; t < t1; ++t) {
          mp.layers.read(t, buf.data());
          unpack_levels(buf, mp.sizes, l);
          combine_levels(l.frame, layers, lv, mp.sizes, height, u, v);
          mp.fc.speed[std::size_t(t)] = mean_speed(u, v);
          if (!frame_done(out, t)) {
            cf.sfs(t, sfs);
            write_frame(out, opt, mask, t, height, sfs, u, v, cf.input(t));
          }
          bar.update(1);
        }
      },
      1);
  bar.done();
}

// The ED curves of --compare's other methods (no frames written), each saved in the flow
// checkpoint once done.
Json compare_curves(const ClipFrames& cf, const ReconOptions& opt, const ResumableDir& out,
                    MainPass& mp, const std::string& name, const std::vector<double>& ed) {
  Json by_method = mp.fc.meta.contains("compare") ? mp.fc.meta["compare"] : Json::object();
  by_method[name] = ed;
  for (ReconMethod m : {ReconMethod::Basic, ReconMethod::Advection, ReconMethod::Multilayer}) {
    if (m == opt.method) continue;
    const std::string other = recon_method_name(m);
    if (by_method.contains(other)) continue;
    VelocityState st;
    Progress bar("recon: compare (" + other + ")", cf.clip.frames - 1);
    stream_velocities(cf.velocity_input(), m, flow_params_for(m, opt.flow), st, {}, kWindow,
                      [&](int) { bar.update(1); });
    bar.done();
    std::vector<double> e = st.ed[std::size_t(choose_layers(st).layers - 1)];
    e[0] = 0.0;
    by_method[other] = e;
    mp.fc.meta["compare"] = by_method;
    write_flow_checkpoint(out.state_path("flow"), mp.fc);
  }
  return by_method;
}

// Before the commit: the checkpoints, then the spools two at a time (freeing their pages in
// the page cache, hundreds of MB, was most of the commit's time on one thread). A run killed
// in between finds no checkpoint and recomputes what it needs, as a fresh run would.
void remove_state(const ResumableDir& out) {
  std::error_code ec;
  for (const char* checkpoint : {"flow", "clip"}) fs::remove(out.state_path(checkpoint), ec);
  const std::vector<fs::path> spools = {out.state_path("layers"), out.state_path("depth"),
                                        out.state_path("light"), out.state_path("input")};
  parallel_for(
      0, int(spools.size()),
      [&](int i0, int i1) {
        std::error_code e;
        for (int i = i0; i < i1; ++i) fs::remove(spools[std::size_t(i)], e);
      },
      1);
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
  const std::size_t px = std::size_t(geo.width) * std::size_t(geo.height);
  const bool light = opt.compare || needs_brightness(opt.method);

  // Pass 1: decode + SFS into the spools and the clip-wide normalisation, or their checkpoint.
  ClipSpools sp;
  ClipCheckpoint clip;
  double earlier = 0;  // seconds the interrupted run spent up to its checkpoint
  if (out.resumed() && read_clip_checkpoint(out.state_path("clip"), clip) &&
      clip.norm.width == geo.width && clip.norm.height == geo.height &&
      spooled_frames(out, px, light) >= clip.frames && restore_timings(clip.meta, tm)) {
    earlier = tm.total;
    sp.depth = FrameSpool(out.state_path("depth"), px * sizeof(float), clip.frames);
    sp.input = FrameSpool(out.state_path("input"), px, clip.frames);
    if (light) sp.light = FrameSpool(out.state_path("light"), px * sizeof(float), clip.frames);
  } else {
    clip = decode_pass(video, geo, opt, out, sp, tm);
    tm.total = t0.seconds();
    clip.meta["stage_seconds"] = timings_json(tm);
    const Stopwatch tc;
    write_clip_checkpoint(out.state_path("clip"), clip);
    tm.checkpoint = tc.seconds();
  }
  const int n = clip.frames;
  const FrameRange range{clip.meta.at("frames").at(0).get<int>(),
                         clip.meta.at("frames").at(1).get<int>()};
  const ClipFrames cf{sp, clip, geo.width, geo.height};

  // Pass 2: the velocities over a window of frames (frames written as they are final).
  Stopwatch t;
  MainPass mp;
  velocity_pass(cf, opt, mask, out, mp, name);
  const LayerChoice choice = choose_layers(mp.fc.state);
  std::vector<double> ed;
  const Json stats = velocity_stats(opt.method, flow_params_for(opt.method, opt.flow), mp.fc.state,
                                    choice, ed, t.seconds() - mp.write_s);
  tm.velocity = t.seconds() - mp.write_s - mp.checkpoint_s;
  tm.checkpoint += mp.checkpoint_s;
  tm.write = mp.write_s;
  release_free_memory();

  PatchInfo& info = rep.info;
  if (opt.compare) {
    t.restart();
    info.extra_metrics["ed_per_frame_by_method"] = compare_curves(cf, opt, out, mp, name, ed);
    tm.compare = t.seconds();
  }
  if (mp.layers.is_open()) {
    t.restart();
    write_layered_frames(cf, opt, mask, out, mp, choice.layers);
    tm.write += t.seconds();
  }
  double speed = 0;
  for (double v : mp.fc.speed) speed += v / n;

  info.ed_per_frame = ed;
  info.extra_metrics["velocity"] = stats;
  info.width = geo.width;
  info.height = geo.height;
  info.frames = n;
  info.fps = video.info().fps > 0 ? video.info().fps : 25.0;
  info.source = source_json(opt, video, range);
  info.method = name;
  info.parameters = parameters_json(opt, clip.norm.range);
  info.extra_metrics["mean_speed"] = speed;
  tm.total = earlier + t0.seconds();
  info.extra_metrics["stage_seconds"] = timings_json(tm);
  info.seconds = tm.total;
  write_json_file(out.dir() / "patch.json", patch_info_to_json(info));
  sp = ClipSpools();
  mp.layers = FrameSpool();
  remove_state(out);
  out.commit();
  release_free_memory();
  return rep;
}

}  // namespace wc
