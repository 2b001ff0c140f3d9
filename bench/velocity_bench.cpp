// The velocity stage alone (recon/velocity_stream.h, no decoding, no writing): the first
// FRAMES (default 33) frames of the bundled boiling pot at its full 352x288, low-passed (σ 1),
// Tsai-Shah SFS and normalised as recon does (0.5/99.5 percentiles, eqs. 3.8-3.9), then
// stream_velocities over them in windows of 16 pairs, for basic, advection and multilayer,
// with 2 threads; and one frame pair's solve_mass_flow (basic, advection) on one thread.
// Counter: sweeps (fine-level work units per pair, all levels); label: `hash`, a 32-bit FNV-1a
// of every velocity and rebuilt height the pass produced (the same hash: the same floats).
// Run: <build>/bin/velocity_bench [--benchmark_filter=...] [--benchmark_repetitions=N]
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/parallel.h"
#include "recon/mass_flow.h"
#include "recon/normalise_heights.h"
#include "recon/preprocess.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/velocity_stream.h"
#include "recon/video_reader.h"

namespace {

using wc::Field;

struct Clip {
  std::vector<Field> light, sfs;
};

const Clip& pot() {
  static const Clip clip = [] {
    const char* s = std::getenv("FRAMES");
    const int n = s ? std::atoi(s) : 33;
    wc::VideoReader reader(WATERCAST_SHARED_DATA "/video/boiling_pot_352x288.avi");
    Clip c;
    Field lum;
    while (int(c.sfs.size()) < n && reader.read(lum)) {
      c.light.push_back(wc::gaussian_lowpass(lum, 1.0f));
      c.sfs.push_back(wc::sfs_tsai_shah(c.light.back(), wc::SfsParams{}));
    }
    const wc::HeightRange r = wc::robust_range(c.sfs, 0.5, 99.5);
    for (Field& h : c.sfs) {
      wc::rescale_to_unit(h, r);
      wc::remove_frame_mean(h);
    }
    wc::remove_temporal_mean(c.sfs);
    return c;
  }();
  return clip;
}

std::uint32_t fnv(std::uint32_t h, const Field& f) {
  const auto* p = reinterpret_cast<const unsigned char*>(f.data());
  for (std::size_t i = 0; i < f.size() * sizeof(float); ++i) h = (h ^ p[i]) * 16777619u;
  return h;
}

std::string hex(std::uint32_t h) {
  char s[16];
  std::snprintf(s, sizeof s, "hash=%08x", h);
  return s;
}

void velocity(benchmark::State& state, wc::ReconMethod method) {
  const Clip& c = pot();
  wc::VelocityInput in;
  in.frames = int(c.sfs.size());
  in.sfs = [&c](int t, Field& f) { f = c.sfs[std::size_t(t)]; };
  in.brightness = [&c](int t, Field& f) { f = c.light[std::size_t(t)]; };
  std::uint32_t hash = 0;
  double sweeps = 0;
  for (auto _ : state) {
    wc::VelocityState st;
    hash = 2166136261u;
    wc::VelocitySink sink;
    sink.frames = [&](const std::vector<wc::VelocityFrame>& frames) {
      state.PauseTiming();
      for (const wc::VelocityFrame& f : frames)
        for (std::size_t i = 0; i < f.u.size(); ++i)
          hash = fnv(fnv(fnv(hash, *f.rebuilt[i]), *f.u[i]), *f.v[i]);
      state.ResumeTiming();
    };
    wc::stream_velocities(in, method, wc::MassFlowParams{}, st, sink);
    sweeps = 0;
    for (const auto& level : st.iterations)
      for (int n : level) sweeps += n;
    sweeps /= double(in.frames - 1);
  }
  state.counters["sweeps"] = sweeps;
  state.SetLabel(hex(hash));
}

void pair(benchmark::State& state, bool advection) {
  const Clip& c = pot();
  wc::MassFlowParams p;
  p.brightness = !advection;
  p.advection = advection;
  const Field none;
  wc::set_thread_count(1);
  wc::FlowResult r;
  for (auto _ : state) {
    if (p.brightness)
      wc::solve_mass_flow(c.light[0], c.light[1], c.sfs[0], c.sfs[1], p, nullptr, r);
    else
      wc::solve_mass_flow(none, none, c.sfs[0], c.sfs[1], p, nullptr, r);
    benchmark::DoNotOptimize(r.u.data());
  }
  wc::set_thread_count(2);
  state.counters["sweeps"] = r.iterations;
  state.SetLabel(hex(fnv(fnv(2166136261u, r.u), r.v)));
}

}  // namespace

int main(int argc, char** argv) {
  wc::set_thread_count(2);
  benchmark::RegisterBenchmark("Velocity/basic", velocity, wc::ReconMethod::Basic)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Velocity/advection", velocity, wc::ReconMethod::Advection)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Velocity/multilayer", velocity, wc::ReconMethod::Multilayer)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Pair1T/basic", pair, false)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Pair1T/advection", pair, true)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
