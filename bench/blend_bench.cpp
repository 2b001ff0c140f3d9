// Blending two 352x288x250 patches held in memory with a 100 px overlap (the thesis's usual
// patch size and overlap; its Matlab blend took 5-15 s): all 250 output frames, the stats pass
// of the damping correction (eqs. 4.3-4.5) included. Target: <= 0.25 s on 2 cores.
// Run: build/bin/blend_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "author/blend.h"
#include "core/patch_source.h"

namespace {

constexpr int kW = 352, kH = 288, kT = 250, kOverlap = 100;

// A patch of travelling waves: smooth in space and time like real water, different per seed.
std::shared_ptr<const wc::PatchSource> waves(int seed) {
  std::vector<wc::PatchFrame> frames;
  frames.reserve(kT);
  for (int t = 0; t < kT; ++t) {
    wc::PatchFrame f(kW, kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const double h = 0.05 * std::sin(0.11 * x + 0.07 * y - 0.3 * t + seed) +
                         0.03 * std::sin(0.05 * x - 0.13 * y + 0.21 * t + 2 * seed);
        f.height(x, y) = float(h);
        f.sfs(x, y) = float(0.5 + h);
        f.u(x, y) = float(0.3 * std::cos(0.09 * x + 0.2 * t + seed));
        f.v(x, y) = float(0.3 * std::sin(0.08 * y - 0.17 * t));
        f.foam(x, y) = float(std::max(0.0, h * 10 - 0.3));
      }
    frames.push_back(std::move(f));
  }
  return std::make_shared<wc::MemoryPatchSource>(std::move(frames), 25.0);
}

void BM_Blend352x288x250(benchmark::State& state) {
  static const auto a = waves(1), b = waves(2);
  const bool correct = state.range(0) != 0;
  wc::PatchFrame out;
  for (auto _ : state) {
    // A new blend every iteration: its stats pass runs again.
    auto blend = wc::make_blend(a, b, wc::BlendAxis::X, kOverlap, correct);
    for (int t = 1; t <= kT; ++t) {
      blend->frame_into(t, out);
      benchmark::DoNotOptimize(out.height.data());
    }
    benchmark::ClobberMemory();
  }
  state.counters["frames/s"] =
      benchmark::Counter(double(state.iterations()) * kT, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Blend352x288x250)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The stats pass alone (the corrected weights over the 100 x 288 overlap, 250 frames).
void BM_BlendWeights(benchmark::State& state) {
  static const auto a = waves(1), b = waves(2);
  wc::Field alpha(kOverlap, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kOverlap; ++x) alpha(x, y) = float(x) / kOverlap;
  for (auto _ : state) {
    auto w = wc::corrected_blend_weights(*a, {kW - kOverlap, 0, kOverlap, kH}, *b,
                                         {0, 0, kOverlap, kH}, alpha, kT, true);
    benchmark::DoNotOptimize(w.wa[0].data());
  }
}
BENCHMARK(BM_BlendWeights)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The generic cached temporal statistics (PatchSource::stats) of one 352x288x250 patch.
void BM_PatchStats(benchmark::State& state) {
  static const auto a = waves(1);
  for (auto _ : state) {
    auto s = wc::compute_patch_stats(*a, 1, kT);
    benchmark::DoNotOptimize(s.mean.height.data());
  }
}
BENCHMARK(BM_PatchStats)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
