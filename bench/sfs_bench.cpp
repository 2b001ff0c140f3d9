// Tsai–Shah shape from shading (recon/sfs_tsai_shah.cpp) on one real frame: the first frame of
// the boiling-pot clip (352x288, the thesis's patch size) and the Mozart image (256x256), with
// the reused-buffer form recon calls once per frame (one workspace per thread). Run:
//   <build>/bin/sfs_bench
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/video_reader.h"

namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(WATERCAST_SHARED_DATA);

wc::Field first_video_frame(const fs::path& path) {
  wc::VideoReader reader(path);
  wc::Field f;
  if (!reader.read(f)) throw wc::Error(path.string() + ": no frame");
  return f;
}

void run(benchmark::State& state, const wc::Field& e) {
  const int iterations = int(state.range(0));
  wc::Field z;
  wc::SfsWorkspace ws;
  wc::sfs_tsai_shah(e, {iterations, 0, 0, 1}, z, ws);  // the buffers exist from here on
  for (auto _ : state) {
    wc::sfs_tsai_shah(e, {iterations, 0, 0, 1}, z, ws);
    benchmark::DoNotOptimize(z.data());
  }
  state.counters["pixels"] = double(e.size());
}

void BM_SfsBoilingPotFrame(benchmark::State& state) {
  static const wc::Field e = first_video_frame(kData / "video/boiling_pot_352x288.avi");
  run(state, e);
}

void BM_SfsMozart(benchmark::State& state) {
  static const wc::Field e = wc::read_grey_image(kData / "sfs/mozart/frontal.png");
  run(state, e);
}

}  // namespace

BENCHMARK(BM_SfsBoilingPotFrame)->Arg(2)->Arg(10)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_SfsMozart)->Arg(2)->Arg(10)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
