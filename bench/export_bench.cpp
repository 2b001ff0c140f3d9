// Exporting one frame of a 1M-triangle surface (45×45 grid, Catmull–Clark level 4: 497,025
// vertices, 991,232 triangles, on a 5 × 5 rectangle) with each exporter's write_frame
// (export/exporter.h): POV-Ray mesh2 include + foam PNG, Blender's per-frame binary + foam
// PNG, OpenVDB level set + vel + foam at 0.02 world units (depth 0.5), the EXR maps at the
// grid's 705×705. Targets (docs/export.md): POV-Ray and Blender <= 1 s, VDB <= 2 s.
// With WATERCAST_EXPORT_BENCH_DIR set, the files are kept there (pov/, blender/) to time
// POV-Ray's parse and Blender's frame change (commands in docs/export.md); frame 2 is then
// written too (untimed). WATERCAST_EXPORT_BENCH_SIDE=N: an N×N grid instead of 45×45.
// Run: build/bin/export_bench [--benchmark_filter=pov]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "author/scene.h"
#include "author/surface_author.h"
#include "export/exporter.h"

namespace {

namespace fs = std::filesystem;

// The grid's side: 45, or WATERCAST_EXPORT_BENCH_SIDE (64: 1,018,081 vertices, 2,032,128
// triangles, for Blender's frame change on a 1M-vertex export).
int grid_side() {
  const char* env = std::getenv("WATERCAST_EXPORT_BENCH_SIDE");
  return env && *env ? std::max(2, std::atoi(env)) : 45;
}

wc::PatchFrame wave(int t) {
  const int kN = grid_side();
  wc::PatchFrame f(kN, kN);
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      const double a = 0.35 * x + 0.2 * y - 0.4 * t;
      f.height(x, y) = float(0.3 * std::sin(a) + 0.1 * std::sin(2.3 * a + 0.3 * y));
      f.sfs(x, y) = f.height(x, y);
      f.u(x, y) = float(0.5 + 0.2 * std::cos(a));
      f.v(x, y) = float(0.1 * std::sin(0.7 * a));
      f.foam(x, y) = float(std::max(0.0, std::sin(a) - 0.6));
    }
  return f;
}

struct Context {
  wc::Scene scene;
  std::unique_ptr<wc::SurfaceAuthor> author;
  std::vector<wc::ObjectPose> poses;
  wc::Field foam_map;
  fs::path dir;
  bool keep = false;
  Context() {
    const char* env = std::getenv("WATERCAST_EXPORT_BENCH_DIR");
    keep = env && *env;
    dir = keep ? fs::path(env)
               : fs::temp_directory_path() / ("export_bench_" + std::to_string(::getpid()));
    std::vector<wc::PatchFrame> frames = {wave(1), wave(2)};
    scene.file = "bench.json";
    scene.fps = 25;
    scene.frames = {1, 2};
    scene.surface.source = std::make_shared<wc::MemoryPatchSource>(std::move(frames), 25.0);
    scene.surface.base.size_x = scene.surface.base.size_y = 5.0;
    scene.surface.shape.height_scale = 0.2;
    scene.surface.shape.fps = 25;
    scene.surface.subdivision = 4;
    scene.export_settings.vdb_voxel_size = 0.02;
    scene.export_settings.vdb_depth = 0.5;
    scene.lights.push_back({});
    author = std::make_unique<wc::SurfaceAuthor>(scene);
    author->load(1);
    author->build();
    foam_map = author->foam_map();
    std::fprintf(stderr, "%zu vertices, %zu triangles a frame; files in %s\n",
                 author->subdivider().vertex_count(), author->subdivider().triangle_count(),
                 dir.c_str());
  }
  ~Context() {
    if (!keep) fs::remove_all(dir);
  }
};

Context& ctx() {
  static Context c;
  return c;
}

void BM_ExportFrame(benchmark::State& state, const char* target) {
  Context& c = ctx();
  wc::ExporterPtr e = wc::make_exporter(target);
  const fs::path d = c.dir / target;
  fs::create_directories(d);
  // Frames 1-2 when the files are kept (both written below), else frame 1 only: finish() checks
  // that every frame of the range is there (Blender's point cache is built from them).
  const wc::FrameRange range = c.keep ? c.scene.frames : wc::FrameRange{1, 1};
  const wc::ExportContext ec{c.scene, c.author->base(), c.author->subdivider(), range, d};
  e->check(ec);
  e->begin(ec);
  const wc::FrameData f{
      1,          c.author->mesh(), c.author->shaped(), c.author->patch().height, c.author->foam(),
      c.foam_map, c.poses};
  for (auto _ : state) e->write_frame(ec, f);
  if (c.keep) {
    // Frame 2 as well, so that the kept export has two different frames (Blender's frame
    // change, scripts/blender_frame_change_bench); then frame 1 again for the next target.
    c.author->load(2);
    c.author->build();
    const wc::Field foam2 = c.author->foam_map();
    e->write_frame(ec, wc::FrameData{2, c.author->mesh(), c.author->shaped(),
                                     c.author->patch().height, c.author->foam(), foam2, c.poses});
    c.author->load(1);
    c.author->build();
  }
  e->finish(ec);
  state.counters["triangles"] = double(c.author->subdivider().triangle_count());
}

BENCHMARK_CAPTURE(BM_ExportFrame, pov, "pov")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ExportFrame, blender, "blender")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ExportFrame, vdb, "vdb")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ExportFrame, exr, "exr")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
