// Authoring one 1024×1024 frame: blend two 520×1024 patches (overlap 16, damping corrected,
// eqs. 4.1–4.5), shape onto a rectangle (Section 4.6), Catmull–Clark level 1 (OpenSubdiv:
// 4.2 M vertices, 8.4 M triangles), write the PLY and the foam EXR. The reference is
// Blender's Ocean modifier at the same grid (1024x1024 cells), measured at start-up by running
// scripts/blender_ocean_bench.py in Blender (`blender -b --python`, the program named by
// $WATERCAST_BLENDER, default blender); without Blender the comparison is left out and said so.
// Run: build/bin/author_bench [--benchmark_filter=AuthorFrame]
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "author/blend.h"
#include "author/ply_writer.h"
#include "author/scene.h"
#include "author/surface_author.h"
#include "core/exr_io.h"

namespace {

namespace fs = std::filesystem;

constexpr int kH = 1024, kHalf = 520, kOverlap = 16, kFrames = 4;

wc::PatchFrame wave(int w, int h, int t, double phase) {
  wc::PatchFrame f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double a = 0.05 * x + 0.03 * y - 0.4 * t + phase;
      f.height(x, y) = float(0.1 * std::sin(a) + 0.05 * std::sin(2.3 * a + 0.1 * y));
      f.sfs(x, y) = f.height(x, y);
      f.u(x, y) = float(0.3 * std::cos(a));
      f.v(x, y) = float(0.2 * std::sin(0.7 * a));
      f.foam(x, y) = float(std::max(0.0, std::sin(a) - 0.6));
    }
  return f;
}

wc::PatchSourcePtr patch(double phase) {
  std::vector<wc::PatchFrame> frames;
  for (int t = 1; t <= kFrames; ++t) frames.push_back(wave(kHalf, kH, t, phase));
  return std::make_shared<wc::MemoryPatchSource>(std::move(frames), 25.0);
}

struct Context {
  wc::Scene scene;
  std::unique_ptr<wc::SurfaceAuthor> author;
  fs::path dir;
  double setup_seconds = 0, stats_seconds = 0;
  Context() {
    dir = fs::temp_directory_path() / ("author_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    scene.file = "bench.json";
    scene.fps = 25;
    scene.frames = {1, kFrames};
    scene.surface.source = wc::make_blend(patch(0.0), patch(1.3), wc::BlendAxis::X, kOverlap, true);
    scene.surface.base.size_x = scene.surface.base.size_y = 10.0;
    scene.surface.shape.height_scale = 0.5;
    scene.surface.shape.fps = 25;
    scene.surface.subdivision = 1;
    auto t0 = std::chrono::steady_clock::now();
    author = std::make_unique<wc::SurfaceAuthor>(scene);  // base grid + OpenSubdiv topology
    auto t1 = std::chrono::steady_clock::now();
    author->load(1);  // the blend's one streaming statistics pass happens here
    auto t2 = std::chrono::steady_clock::now();
    setup_seconds = std::chrono::duration<double>(t1 - t0).count();
    stats_seconds = std::chrono::duration<double>(t2 - t1).count();
    std::fprintf(stderr,
                 "setup (once per scene): topology %.3f s, blend statistics %.3f s; "
                 "%zu vertices, %zu triangles a frame\n",
                 setup_seconds, stats_seconds, author->subdivider().vertex_count(),
                 author->subdivider().triangle_count());
  }
  ~Context() { fs::remove_all(dir); }
};

Context& ctx() {
  static Context c;
  return c;
}

// Blender's Ocean modifier on a 1024x1024 grid: seconds a frame (median of 5), measured by
// scripts/blender_ocean_bench.py once per run; 0 when Blender cannot be run (said on stderr).
double blender_ocean_seconds() {
  static const double seconds = [] {
    // __FILE__ may be relative to the object's folder (BUILD/bench; ccache rewrites paths),
    // and this program is BUILD/bin/author_bench.
    fs::path source(__FILE__);
    if (source.is_relative())
      source = fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "bench" / source;
    const fs::path script = fs::weakly_canonical(source).parent_path().parent_path() / "scripts" /
                            "blender_ocean_bench.py";
    const char* env = std::getenv("WATERCAST_BLENDER");
    const std::string cmd = std::string(env && *env ? env : "blender") +
                            " -b --factory-startup --python '" + script.string() +
                            "' -- 1024 5 2>&1";
    std::FILE* p = ::popen(cmd.c_str(), "r");
    double s = 0;
    long vertices = 0;
    if (p) {
      char line[512];
      while (std::fgets(line, sizeof line, p))
        if (std::sscanf(
                line,
                "WATERCAST_OCEAN grid=%*d vertices=%ld resolution=%*d frames=%*d median_s=%lf",
                &vertices, &s) == 2)
          break;
      while (std::fgets(line, sizeof line, p)) {
      }
      ::pclose(p);
    }
    if (s > 0)
      std::fprintf(stderr,
                   "Blender Ocean modifier, 1024x1024 (%ld vertices): %.3f s a frame (%s)\n",
                   vertices, s, script.c_str());
    else
      std::fprintf(stderr, "Blender Ocean not measured: `%s` gave no timing\n", cmd.c_str());
    return s;
  }();
  return seconds;
}

// User + system CPU seconds of the whole process (all threads).
double process_cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
         1e-6 * u.ru_stime.tv_usec;
}

void BM_AuthorFrame(benchmark::State& state) {
  Context& c = ctx();
  const double blender = blender_ocean_seconds();  // Blender runs once, before the timing
  int t = 0;
  const double cpu0 = process_cpu_seconds();
  for (auto _ : state) {
    t = t % kFrames + 1;
    c.author->load(t);
    c.author->build();
    wc::write_surface_ply(c.dir / "surface.ply", c.author->mesh());
    const wc::Field foam = c.author->foam_map();
    wc::write_exr(c.dir / "foam.exr", {{"foam", &foam, wc::ChannelType::Float}});
  }
  // Blender's seconds a frame over ours: > 1 means faster than Blender's Ocean.
  if (blender > 0) {
    state.counters["Blender Ocean s/frame"] = blender;
    state.counters["x Blender Ocean speed"] =
        benchmark::Counter(blender * double(state.iterations()), benchmark::Counter::kIsRate);
  }
  state.counters["process CPU s/frame"] = (process_cpu_seconds() - cpu0) / state.iterations();
}
BENCHMARK(BM_AuthorFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_BlendFrame(benchmark::State& state) {
  Context& c = ctx();
  int t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(&c.author->load(t = t % kFrames + 1));
}
BENCHMARK(BM_BlendFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ShapeAndSubdivide(benchmark::State& state) {
  Context& c = ctx();
  c.author->load(1);
  for (auto _ : state) c.author->build();
}
BENCHMARK(BM_ShapeAndSubdivide)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WritePly(benchmark::State& state) {
  Context& c = ctx();
  c.author->load(1);
  c.author->build();
  for (auto _ : state) wc::write_surface_ply(c.dir / "surface.ply", c.author->mesh());
  state.SetBytesProcessed(state.iterations() * std::int64_t(fs::file_size(c.dir / "surface.ply")));
}
BENCHMARK(BM_WritePly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WriteFoamExr(benchmark::State& state) {
  Context& c = ctx();
  c.author->load(1);
  c.author->build();
  for (auto _ : state) {
    const wc::Field foam = c.author->foam_map();
    wc::write_exr(c.dir / "foam.exr", {{"foam", &foam, wc::ChannelType::Float}});
  }
}
BENCHMARK(BM_WriteFoamExr)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
