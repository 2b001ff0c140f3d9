// EXR patch-frame write and read throughput (352x288, the thesis's usual patch size).
// Run: build/bin/exr_io_bench
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "core/patch.h"

namespace {

wc::PatchFrame make_frame(int w, int h) {
  std::mt19937 rng(7);
  std::normal_distribution<float> d(0.0f, 0.1f);
  wc::PatchFrame f(w, h);
  for (wc::Field* c : {&f.height, &f.sfs, &f.u, &f.v, &f.foam})
    for (std::size_t i = 0; i < c->size(); ++i) c->data()[i] = d(rng);
  return f;
}

std::filesystem::path bench_file() {
  return std::filesystem::temp_directory_path() / "wc_exr_bench.exr";
}

void BM_WritePatchFrame(benchmark::State& state) {
  const int w = int(state.range(0)), h = int(state.range(1));
  const auto f = make_frame(w, h);
  for (auto _ : state) wc::write_patch_frame(bench_file(), f);
  state.SetBytesProcessed(state.iterations() * std::int64_t(w) * h * (4 * 4 + 2));
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ReadPatchFrame(benchmark::State& state) {
  const int w = int(state.range(0)), h = int(state.range(1));
  wc::write_patch_frame(bench_file(), make_frame(w, h));
  for (auto _ : state) benchmark::DoNotOptimize(wc::read_patch_frame(bench_file(), w, h));
  state.SetBytesProcessed(state.iterations() * std::int64_t(w) * h * (4 * 4 + 2));
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_WritePatchFrame)->Args({352, 288})->Args({1024, 1024})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadPatchFrame)->Args({352, 288})->Args({1024, 1024})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
