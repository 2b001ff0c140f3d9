// Frames per second of the whole reconstruction (decode, low-pass, SFS,
// velocity, heights rebuilt, foam, EXR write) on the boiling-pot clip at its
// full 352x288, for the basic and multilayer methods, with the time of each
// stage per frame; and OpenCV's Farneback optical flow on the same frames for
// scale. The thesis reports about 10 frames/s (basic) and half that (extended)
// in C++ on 2013 hardware; the targets here are 50 and 25 frames/s on 2 cores.
// Run: <build>/bin/recon_bench [--benchmark_filter=...]; WATERCAST_BENCH_FRAMES
// sets the frames per run (default 50).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <opencv2/video/tracking.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "recon/recon_pipeline.h"
#include "recon/video_reader.h"

namespace {

namespace fs = std::filesystem;

const fs::path kClip = fs::path(WATERCAST_SHARED_DATA) / "video/boiling_pot_352x288.avi";

int bench_frames() {
  const char* s = std::getenv("WATERCAST_BENCH_FRAMES");
  const int n = s ? std::atoi(s) : 50;
  return n >= 2 ? n : 50;
}

// CPU seconds of the whole process (every thread), user + system.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

fs::path bench_dir() {
  return fs::temp_directory_path() / ("wc_recon_bench_" + std::to_string(::getpid()));
}

void BM_Recon(benchmark::State& state, wc::ReconMethod method) {
  const int n = bench_frames();
  wc::ReconOptions o;
  o.video = kClip;
  o.output = bench_dir() / "patch";
  o.frames = wc::FrameRange{1, n};
  o.method = method;
  fs::create_directories(bench_dir());
  wc::ReconTimings sum;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    const wc::ReconReport r = wc::run_recon(o);
    const wc::ReconTimings& t = r.timings;
    sum.decode += t.decode;
    sum.sfs += t.sfs;
    sum.normalise += t.normalise;
    sum.velocity += t.velocity;
    sum.write += t.write;
  }
  const double cpu = process_cpu_seconds() - cpu0;
  const double frames = double(n) * double(state.iterations());
  state.counters["frames/s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  // CPU time of all threads per frame: on a loaded machine the wall-clock rate says little;
  // 2000 / cpu_ms is the rate two otherwise idle cores would give at perfect parallelism.
  state.counters["cpu_ms"] = 1e3 * cpu / frames;
  // Milliseconds per frame of each stage.
  state.counters["decode_ms"] = 1e3 * sum.decode / frames;
  state.counters["sfs_ms"] = 1e3 * sum.sfs / frames;
  state.counters["norm_ms"] = 1e3 * sum.normalise / frames;
  state.counters["velocity_ms"] = 1e3 * sum.velocity / frames;
  state.counters["write_ms"] = 1e3 * sum.write / frames;
  std::error_code ec;
  fs::remove_all(bench_dir(), ec);
}

// Farneback on the same frames (decoded once, outside the timing), 8-bit as
// OpenCV takes it.
void BM_Farneback(benchmark::State& state) {
  const int n = bench_frames();
  std::vector<cv::Mat> frames;
  wc::VideoReader video(kClip);
  wc::read_video_frames(video, wc::FrameRange{1, n}, [&](int, const wc::Field& f) {
    cv::Mat m(f.height(), f.width(), CV_8UC1);
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x)
        m.at<unsigned char>(y, x) = cv::saturate_cast<unsigned char>(f(x, y) * 255.0f);
    frames.push_back(m);
  });
  cv::Mat flow;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state)
    for (int t = 0; t + 1 < n; ++t) {
      cv::calcOpticalFlowFarneback(frames[std::size_t(t)], frames[std::size_t(t + 1)], flow, 0.5, 3,
                                   15, 3, 5, 1.2, 0);
      benchmark::DoNotOptimize(flow.data);
    }
  const double pairs = double(n - 1) * double(state.iterations());
  state.counters["frames/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = 1e3 * (process_cpu_seconds() - cpu0) / pairs;
}

BENCHMARK_CAPTURE(BM_Recon, basic, wc::ReconMethod::Basic)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_Recon, multilayer, wc::ReconMethod::Multilayer)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_Farneback)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
