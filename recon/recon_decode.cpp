// Decode, crop or rectify, luminance, low-pass and Tsai-Shah SFS per frame (recon_decode.h).
#include "recon/recon_decode.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_pipeline.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/limits.h"
#include "core/parallel.h"
#include "core/progress.h"

namespace wc {

namespace {

// Per pixel of a frame, what a recon holds at most: the velocity stage's window (17 frames of
// targets, rebuilt heights, velocities and luminance, the pyramid's levels a third more), the
// solver's buffers per thread, the frames in flight in the decode stage and in the writer
// (docs/recon_pipeline.md "Memory"; measured peaks at 1280x720: basic 760, multilayer 850
// bytes a pixel, the program's own ~60 MB included).
constexpr double kReconBytesPerPixel = 1024;

void check_clip_memory(const ReconOptions& opt, const VideoReader& video, const FrameGeometry& g) {
  const std::string need = memory_shortfall(recon_memory_bytes(g));
  if (need.empty()) return;
  const std::string what = "recon of " + size_text(g.width, g.height) + " frames " + need;
  if (opt.rectify)
    throw UsageError("--rectify-size " + std::to_string(g.width) + "," + std::to_string(g.height) +
                     ": " + what);
  if (opt.roi)
    throw UsageError("--roi " + std::to_string(opt.roi->x) + "," + std::to_string(opt.roi->y) +
                     "," + std::to_string(opt.roi->w) + "," + std::to_string(opt.roi->h) + ": " +
                     what);
  throw Error(video.path().string() + ": " + what + "; give a smaller --roi");
}

// One frame on its way through decode_frames.
struct FrameJob {
  Field luminance;
  DecodedFrame out;
  double decode_s = 0, sfs_s = 0;
};

// The jobs in flight, owned here rather than by the pipeline's tokens: a pipeline cancelled by
// an exception (a truncated video) may drop the tokens it holds without destroying them (seen
// as a leaked FrameJob under LeakSanitizer). A finished job is handed out again.
class FrameJobs {
 public:
  FrameJob* get() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) {
      all_.push_back(std::make_unique<FrameJob>());
      return all_.back().get();
    }
    FrameJob* j = free_.back();
    free_.pop_back();
    return j;
  }
  void put(FrameJob* j) {
    const std::lock_guard<std::mutex> lock(mutex_);
    *j = FrameJob();
    free_.push_back(j);
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<FrameJob>> all_;
  std::vector<FrameJob*> free_;
};

}  // namespace

Field FrameGeometry::apply(const Field& frame) const {
  if (map) {
    Field f = rectify_frame(frame, *map);
    clamp_unit(f);
    return f;
  }
  if (roi) return crop(frame, *roi);
  return frame;
}

FrameGeometry make_geometry(const ReconOptions& opt, const VideoReader& video) {
  const VideoInfo& vi = video.info();
  if (vi.width < kMinReconSize || vi.height < kMinReconSize)
    throw Error(video.path().string() + ": frames are " + size_text(vi.width, vi.height) +
                "; recon needs at least " + size_text(kMinReconSize, kMinReconSize) + " pixels");
  FrameGeometry g;
  g.width = vi.width;
  g.height = vi.height;
  if (opt.roi) {
    check_roi(*opt.roi, vi.width, vi.height, "--roi");
    g.roi = opt.roi;
    g.width = opt.roi->w;
    g.height = opt.roi->h;
  }
  if (opt.rectify) {
    check_rectify_quad(opt.rectify->quad, vi.width, vi.height, "--rectify");
    g.map = make_rectify_map(*opt.rectify);
    g.width = opt.rectify->width;
    g.height = opt.rectify->height;
  }
  check_clip_memory(opt, video, g);
  return g;
}

bool needs_brightness(ReconMethod m) {
  return m == ReconMethod::Basic || m == ReconMethod::HornSchunck || m == ReconMethod::Nakajima;
}

double recon_memory_bytes(const FrameGeometry& g) {
  return double(g.width) * double(g.height) * kReconBytesPerPixel;
}

// Decoding is sequential; crop/rectify, low-pass and SFS of one frame overlap the decoding of
// the next (a TBB pipeline, at most a few frames in flight). Stage times are per-frame sums.
FrameRange decode_frames(VideoReader& video, const FrameGeometry& geo, const ReconOptions& opt,
                         int skip, const std::function<void(DecodedFrame&)>& done,
                         const std::function<void(DecodedFrame&)>& collect, ReconTimings& tm) {
  VideoFrames frames(video, opt.frames);
  const int expected = opt.frames ? opt.frames->count() : video.info().reported_frames;
  Progress bar("recon: decode + SFS", expected);
  tbb::enumerable_thread_specific<SfsWorkspace> workspaces;
  int index = 0, collected = 0;
  FrameJobs jobs;
  const auto next_job = [&]() -> FrameJob* {  // the next decoded frame, or nullptr at the end
    const Stopwatch t0;
    FrameJob* job = jobs.get();
    int t = 0;
    for (;;) {
      if (!frames.next(job->luminance, t)) {
        jobs.put(job);
        return nullptr;
      }
      if (index >= skip) break;
      ++index;  // spooled by the interrupted run
      bar.update(1);
    }
    job->out.index = index++;
    job->decode_s = t0.seconds();
    return job;
  };
  const auto process = [&](FrameJob* job) -> FrameJob* {
    Stopwatch t0;
    // The whole frame (no --roi, no --rectify) is the luminance itself: moved, not copied.
    const Field f = geo.roi || geo.map ? geo.apply(job->luminance) : std::move(job->luminance);
    job->luminance = Field();
    job->out.input = to_grey_bytes(f);
    job->out.lowpassed = gaussian_lowpass(f, opt.sigma);
    job->decode_s += t0.seconds();
    t0.restart();
    sfs_tsai_shah(job->out.lowpassed, opt.sfs, job->out.depth, workspaces.local());
    job->sfs_s = t0.seconds();
    t0.restart();
    if (done) done(job->out);
    job->decode_s += t0.seconds();
    return job;
  };
  const auto collect_job = [&](FrameJob* job) {
    collect(job->out);
    ++collected;
    tm.decode += job->decode_s;
    tm.sfs += job->sfs_s;
    jobs.put(job);
    bar.update(1);
  };
  const int in_flight = 2 * std::max(1, thread_count());
#ifdef WATERCAST_TSAN_PARALLEL
  // ThreadSanitizer build (core/parallel.h): the same stages without TBB's pipeline, whose
  // ordering happens inside the uninstrumented libtbb: batches decoded in order here,
  // processed by parallel_for (std::threads under TSan), collected in order.
  for (bool more = true; more;) {
    std::vector<FrameJob*> batch;
    while (more && int(batch.size()) < in_flight) {
      FrameJob* job = next_job();
      if (job)
        batch.push_back(job);
      else
        more = false;
    }
    parallel_for(
        0, int(batch.size()),
        [&](int i0, int i1) {
          for (int i = i0; i < i1; ++i) process(batch[std::size_t(i)]);
        },
        1);
    for (FrameJob* job : batch) collect_job(job);
  }
#else
  const auto decode = [&](tbb::flow_control& fc) -> FrameJob* {
    FrameJob* job = next_job();
    if (!job) fc.stop();
    return job;
  };
  tbb::parallel_pipeline(
      std::size_t(in_flight),
      tbb::make_filter<void, FrameJob*>(tbb::filter_mode::serial_in_order, decode) &
          tbb::make_filter<FrameJob*, FrameJob*>(tbb::filter_mode::parallel, process) &
          tbb::make_filter<FrameJob*, void>(tbb::filter_mode::serial_in_order, collect_job));
#endif
  bar.done();
  const int n = std::min(skip, index) + collected;
  if (n < 2)
    throw Error(video.path().string() + ": has " + (n == 1 ? "only 1 frame" : "no frames") +
                "; recon needs at least 2");
  return frames.range();
}

}  // namespace wc
