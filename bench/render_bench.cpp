// The renderer's speed targets (issue 10, docs/rendering.md "Speed"):
//  1. rays per second on a 1M-triangle water frame through the renderer (render_tiles: camera,
//     shading, next-event estimation, MIS, film) against a bare rtcIntersect1/rtcOccluded1
//     loop over THE SAME RAYS, in the same run (target >= 60%): the renderer's frame is
//     rendered once with World::log_rays recording every ray it traces (camera, bounce and
//     shadow rays; in caustics "off" a shadow ray through the water is ONE rtcOccluded1 whose
//     occlusion filter on the water records the crossings and rejects them, as the renderer
//     traces it, render/shadow_filter.h), then the recorded rays are replayed through a plain
//     static Embree scene of the same triangles (single level, one BVH, same time steps for
//     motion blur; its water's occlusion filter only rejects, for the rays that pass the
//     water), and through World::intersect/occluded/water_crossings; one thread, CPU time,
//     the best of three interleaved rounds;
//  2. a 2M-triangle frame at 640x360 and 16 spp: time and peak memory (RSS);
//  3. the per-frame overhead (authoring + BVH update + writing the film) against that frame's
//     render (target < 10%), as the wall time a frame costs beyond its pure render.
// The water: a synthetic wave field (the sum of travelling sines, as bench/author_bench.cpp)
// on an N x N patch, subdivision 0 (2 (N-1)^2 triangles), sun and sky, the bed below.
// Run: build/bin/render_bench [--threads N] [--part 1|2] [--triangles] (N for parts 2 and 3;
// 0: all cores; part 2 is the big frame with its overhead, 1 the ray throughput; default both;
// --triangles: part 1 with the water as Embree triangles even where it is a grid, for the
// comparison in docs/rendering.md)
#include <embree3/rtcore.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "author/scene.h"
#include "author/surface_author.h"
#include "core/parallel.h"
#include "core/patch_source.h"
#include "core/progress.h"
#include "render/camera.h"
#include "render/device.h"
#include "render/geometry.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/render.h"
#include "render/sampler.h"
#include "render/shadow_filter.h"
#include "render/water_grid.h"

namespace {

namespace fs = std::filesystem;
// CPU time of the calling thread (part 1 runs on one thread): a number that holds on a
// machine other jobs load, where wall-clock time does not.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double process_cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec) +
         double(ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_stime.tv_usec);
}

double rss_mb() {  // the resident set now (/proc/self/statm, pages)
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Whether OpenImageIO's library is mapped into the process (the media module loaded).
bool openimageio_loaded() {
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);)
    if (line.find("libOpenImageIO") != std::string::npos) return true;
  return false;
}

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

// The bench's water, frame t of an n x n patch, written into f (its storage kept).
void wave_into(int n, int t, wc::PatchFrame& f) {
  wc::resize_frame(f, n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double a = 0.05 * x + 0.03 * y - 0.4 * t;
      f.height(x, y) = float(0.1 * std::sin(a) + 0.05 * std::sin(2.3 * a + 0.1 * y) +
                             0.02 * std::sin(0.31 * x - 0.17 * y + 0.9 * t));
      f.sfs(x, y) = f.height(x, y);
      f.u(x, y) = float(0.3 * std::cos(a));
      f.v(x, y) = float(0.2 * std::sin(0.7 * a));
      f.foam(x, y) = float(std::max(0.0, std::sin(a) - 0.6));
    }
}

// The wave as a patch source computed frame by frame, as `watercast render` reads a patch
// folder (DiskPatchSource): no frame held between requests (3 frames of 1001^2 held in memory
// were 57 MB of the bench's own, docs/rendering.md "Memory").
class WaveSource final : public wc::ComputedPatchSource {
 public:
  WaveSource(int n, int frames) : n_(n), frames_(frames) {}
  int width() const override { return n_; }
  int height() const override { return n_; }
  int frames() const override { return frames_; }
  double fps() const override { return 25.0; }
  void frame_into(int t, wc::PatchFrame& out) const override {
    check_frame(t);
    wave_into(n_, t, out);
  }

 private:
  int n_, frames_;
};

wc::Scene water_scene(int n, int frames) {
  wc::Scene sc;
  sc.file = "render_bench.json";
  sc.name = "render_bench";
  sc.fps = 25;
  sc.frames = {1, frames};
  sc.surface.source = std::make_shared<WaveSource>(n, frames);
  sc.surface.base.size_x = sc.surface.base.size_y = 10.0;
  sc.surface.shape.height_scale = 1.0;
  sc.surface.shape.fps = 25;
  sc.surface.subdivision = 0;
  sc.camera.position = {0, -7, 3};
  sc.camera.look_at = {0, 0, 0};
  sc.camera.fov_deg = 50;
  wc::LightSettings sun;
  sun.direction = {-0.3, -0.5, -1};
  sun.intensity = 3;
  sc.lights = {sun};
  sc.environment.ground = true;
  sc.environment.ground_depth = 1.0;
  return sc;
}

wc::RenderSettings settings(int w, int h, int spp) {
  wc::RenderSettings rs;
  rs.width = w;
  rs.height = h;
  rs.spp = spp;
  rs.shutter = 0.5;
  return rs;
}

// The bare reference: the same mesh and bed in a plain static Embree scene (one BVH, build
// quality medium, robust), the water as the same kind of Embree geometry World gives it (a
// grid where its triangles form one, render/water_grid.h, else its triangles); with `steps` 2
// the water's two time steps across the shutter as World makes them (position -+ velocity *
// dt / 2).
// The bare scene's occlusion context: `pass` lets an occlusion ray through the water.
struct BareContext {
  RTCIntersectContext ctx;
  bool pass = false;
};

void bare_pass_filter(const RTCFilterFunctionNArguments* args) {
  if (!reinterpret_cast<const BareContext*>(args->context)->pass) return;
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

struct BareScene {
  RTCScene scene = nullptr;
  BareScene(const wc::EmbreeDevice& dev, const wc::Mesh& m, float ground_z, int steps, float dt,
            bool use_grid) {
    scene = rtcNewScene(dev.get());
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    std::vector<std::vector<wc::Vec3f>> p(std::size_t(steps), m.position);
    for (int s = 0; s < steps && steps > 1; ++s)
      for (std::size_t i = 0; i < m.position.size(); ++i)
        p[std::size_t(s)][i] = m.position[i] + m.velocity[i] * ((float(s) - 0.5f) * dt);
    wc::WaterGrid grid;
    if (use_grid && wc::find_water_grid(m, grid))
      add_grid(dev, p, grid);
    else
      add(dev, p, m.triangles, true);
    const float L = 1e4f;
    add(dev, {{{-L, -L, ground_z}, {L, -L, ground_z}, {L, L, ground_z}, {-L, L, ground_z}}},
        {{0, 1, 2}, {0, 2, 3}}, false);
    rtcCommitScene(scene);
    dev.check("bare scene");
  }
  ~BareScene() { rtcReleaseScene(scene); }
  void add(const wc::EmbreeDevice& dev, const std::vector<std::vector<wc::Vec3f>>& p,
           const std::vector<std::array<int, 3>>& tri, bool water) {
    RTCGeometry g = rtcNewGeometry(dev.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryTimeStepCount(g, unsigned(p.size()));
    for (std::size_t s = 0; s < p.size(); ++s) {
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, unsigned(s),
                                                            RTC_FORMAT_FLOAT3, 12, p[s].size()));
      std::memcpy(v, p[s].data(), p[s].size() * 12);
    }
    auto* ix = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, tri.size()));
    std::memcpy(ix, tri.data(), tri.size() * 12);
    if (water) rtcSetGeometryOccludedFilterFunction(g, &bare_pass_filter);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  void add_grid(const wc::EmbreeDevice& dev, const std::vector<std::vector<wc::Vec3f>>& p,
                const wc::WaterGrid& grid) {
    RTCGeometry g = rtcNewGeometry(dev.get(), RTC_GEOMETRY_TYPE_GRID);
    rtcSetGeometryTimeStepCount(g, unsigned(p.size()));
    for (std::size_t s = 0; s < p.size(); ++s) {
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, unsigned(s),
                                                            RTC_FORMAT_FLOAT3, 12, p[s].size()));
      for (int y = 0; y < grid.height; ++y)
        for (int x = 0; x < grid.width; ++x) {
          const wc::Vec3f& q = p[s][grid.mesh_vertex(x, y)];
          float* o = v + 3 * (std::size_t(y) * std::size_t(grid.width) + std::size_t(x));
          o[0] = q.x, o[1] = q.y, o[2] = q.z;
        }
    }
    auto* t = static_cast<RTCGrid*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_GRID, 0, RTC_FORMAT_GRID, sizeof(RTCGrid), grid.tiles.size()));
    std::memcpy(t, grid.tiles.data(), grid.tiles.size() * sizeof(RTCGrid));
    rtcSetGeometryOccludedFilterFunction(g, &bare_pass_filter);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  unsigned hit(const wc::Ray& r) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    wc::to_embree(r, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    return rh.hit.primID;
  }
  bool occluded(const wc::Ray& r, bool pass_water) const {
    BareContext c;
    rtcInitIntersectContext(&c.ctx);
    c.pass = pass_water;
    RTCRay ray;
    wc::to_embree(r, ray);
    rtcOccluded1(scene, &c.ctx, &ray);
    return ray.tfar < 0.f;
  }
};

template <typename F>
double cpu_of(F&& body) {
  const double t0 = thread_cpu_seconds();
  body();
  return thread_cpu_seconds() - t0;
}

void ray_throughput(bool triangles) {
  std::printf("== 1. rays per CPU-second, 1M-triangle water frame, one thread ==\n");
  wc::set_thread_count(1);
  const wc::Scene sc = water_scene(708, 1);
  wc::SurfaceAuthor author(sc);
  author.load(1);
  author.build();
  const wc::Mesh& mesh = author.mesh();
  const wc::RenderSettings blur = settings(320, 180, 4);
  wc::RenderSettings still = blur;
  still.shutter = 0;
  wc::EmbreeDevice dev;
  wc::SurfaceFrame sf;
  sf.mesh = &mesh;
  const wc::Camera cam(sc.camera, blur.width, blur.height);
  const wc::LightSet lights(sc);
  const auto style = wc::make_style("photoreal");
  wc::WaterOptics water;
  water.sigma_a = wc::Rgb(sc.environment.water_absorption);
  water.deep_colour = wc::Rgb(sc.environment.water_color);
  water.ior = float(sc.environment.water_ior);
  water.ambient = wc::downwelling_radiance(lights, {0, 0, 1});
  unsigned sink = 0;
  for (const wc::RenderSettings* rs : {&blur, static_cast<const wc::RenderSettings*>(&still)}) {
    wc::WorldOptions wo;
    wo.grid = !triangles;
    wc::World world(dev, sc, *rs, 0.0, wo);  // the water rests at z = 0
    world.update({sf}, {}, {});
    const float dt = float(rs->shutter / sc.fps);
    const BareScene bare(dev, mesh, world.ground_z(), rs->shutter > 0 ? 2 : 1, dt,
                         world.grid_surfaces() > 0);
    const auto direct = wc::make_direct_light(rs->caustics, world, lights, water);
    const wc::FrameView view{world, lights, cam, *rs, *style, *direct, water, sc.fps, 1};
    std::vector<wc::World::TracedRay> log;
    wc::Film film;
    world.log_rays(&log);
    const wc::RenderStats counted = wc::render_tiles(view, film, "");
    world.log_rays(nullptr);
    std::size_t occl = 0, through = 0;
    for (const auto& r : log) occl += r.occlusion, through += r.through_water;
    std::printf(
        "shutter %.1f: %zu triangles (the water as Embree %s); the renderer traced %zu rays (%zu "
        "rtcIntersect1, %zu "
        "rtcOccluded1 of which %zu pass the water; it counted %llu), %.2f a camera sample\n",
        rs->shutter, world.triangle_count(), world.grid_surfaces() ? "grid" : "triangles",
        log.size(), log.size() - occl, occl, through, (unsigned long long)counted.rays,
        double(log.size()) / double(counted.samples));
    double t_bare = 1e30, t_world = 1e30, t_full = 1e30;
    for (int round = 0; round < 3; ++round) {
      t_bare = std::min(t_bare, cpu_of([&] {
                          for (const auto& r : log)
                            sink += r.occlusion ? bare.occluded(r.ray, r.through_water)
                                                : bare.hit(r.ray);
                        }));
      t_world = std::min(t_world, cpu_of([&] {
                           wc::WaterCrossings xs;
                           for (const auto& r : log)
                             sink += r.through_water ? world.water_crossings(r.ray, xs)
                                     : r.occlusion   ? world.occluded(r.ray)
                                                     : world.intersect(r.ray).prim_id;
                         }));
      t_full = std::min(t_full, cpu_of([&] { wc::render_tiles(view, film, ""); }));
    }
    const double n = double(log.size()) * 1e-6;
    const double bare_mr = n / t_bare, world_mr = n / t_world, full_mr = n / t_full;
    std::printf("  bare rtcIntersect1/rtcOccluded1 over those rays:  %.3f Mrays/s (%.2f CPU s)\n",
                bare_mr, t_bare);
    std::printf(
        "  World::intersect/occluded/water_crossings, same:  %.3f Mrays/s (%.0f%% of bare)\n",
        world_mr, 100 * world_mr / bare_mr);
    std::printf(
        "  renderer full path tracing (%dx%d, %d spp):        %.3f Mrays/s (%.0f%% of bare; %.2f "
        "CPU s; shading, sampling and film included)\n",
        rs->width, rs->height, rs->spp, full_mr, 100 * full_mr / bare_mr, t_full);
  }
  if (sink == 42) std::printf(" ");
}

// Parts 2 and 3 through `watercast render`'s own frame loop (render_scene: in-process
// authoring, the World's update, the tiles, each EXR written on a second thread while the
// next frame authors and renders): frames 1-3 of the wave scene. The overhead per frame is
// the honest wall-clock extra: the wall time of frames 2-3 (from the start of frame 2's
// authoring until frame 3's image is written) minus their pure render time, halved.
void big_frame(int threads) {
  wc::set_thread_count(threads);
  std::printf("== 2./3. 2M-triangle frame, 640x360, 16 spp, %s threads ==\n",
              threads ? std::to_string(threads).c_str() : "all");
  const wc::Scene sc = water_scene(1001, 3);
  std::printf("RSS after the scene (its patch computed frame by frame): %.0f MB\n", rss_mb());
  const wc::RenderSettings rs = settings(640, 360, 16);
  const fs::path out = fs::temp_directory_path() / ("render_bench_" + std::to_string(::getpid()));
  fs::create_directories(out);
  wc::RenderJob job;
  job.pattern = (out / "frame.####.exr").string();
  const double c0 = process_cpu_seconds();
  job.on_frame = [&](const wc::FrameTiming& ft) {
    std::printf(
        "frame %d: render %.2f s wall (%.3f M camera samples/s, %.3f Mrays/s); authoring + "
        "World update %.3f s (World %.3f s); image written at %.2f s (the write and the rest "
        "%.3f s); RSS %.0f MB, peak so far %.0f MB\n",
        ft.frame, ft.render_seconds, double(ft.samples) / ft.render_seconds * 1e-6,
        double(ft.rays) / ft.render_seconds * 1e-6, ft.update_seconds, ft.world_seconds,
        ft.written_at, ft.written_at - ft.started_at - ft.update_seconds - ft.render_seconds,
        rss_mb(), peak_rss_mb());
  };
  wc::Progress::set_quiet(true);
  const wc::RenderRunResult r = wc::render_scene(sc, rs, job);
  const double cpu = process_cpu_seconds() - c0;
  fs::remove_all(out);
  if (r.timings.size() != 3) throw std::runtime_error("expected 3 rendered frames");
  const wc::FrameTiming& f2 = r.timings[1];
  const wc::FrameTiming& f3 = r.timings[2];
  const double wall23 = r.seconds - f2.started_at;
  const double render23 = f2.render_seconds + f3.render_seconds;
  const double overhead = (wall23 - render23) / 2;
  std::uint64_t samples = 0;
  for (const auto& t : r.timings) samples += t.samples;
  std::printf(
      "set-up (device, World, subdivision topology) %.2f s; 3 frames in %.2f s wall, %.2f CPU "
      "s in all (%.3f M camera samples per CPU-second, set-up and writes included)\n",
      r.setup_seconds, r.seconds, cpu, double(samples) / cpu * 1e-6);
  std::printf(
      "overhead per frame (frames 2-3: wall %.2f s - render %.2f s, over 2): %.3f s = %.1f%% of "
      "the mean render %.2f s\n",
      wall23, render23, overhead, 100 * overhead / (render23 / 2), render23 / 2);
  std::printf("peak RSS %.0f MB; OpenImageIO %s\n", peak_rss_mb(),
              openimageio_loaded() ? "loaded" : "never loaded (EXR through OpenEXR)");
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0, part = 0;
  bool triangles = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--triangles") == 0) {
      triangles = true;
    } else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--part") == 0 && i + 1 < argc) {
      part = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: render_bench [--threads N] [--part 1|2] [--triangles]\n");
      return 2;
    }
  }
  try {
    // The big frame first: its peak RSS is then the process's.
    if (part != 1) big_frame(threads);
    if (part != 2) ray_throughput(triangles);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
