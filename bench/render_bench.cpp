// The renderer's speed targets (issue 10, docs/rendering.md "Speed"):
//  1. rays per second on a 1M-triangle water frame through the renderer's path against a bare
//     rtcIntersect1/rtcOccluded1 loop over the same rays, in the same run (target >= 60%);
//     one thread (per core), the rays a path tracer traces: camera rays, one cosine bounce
//     from each camera hit and one shadow ray to the sun from it;
//  2. a 2M-triangle frame at 640x360 and 16 spp: time and peak memory (RSS);
//  3. the per-frame overhead (authoring + BVH refit + writing the film) against that frame's
//     render (target < 10%).
// The water: a synthetic wave field (the sum of travelling sines, as bench/author_bench.cpp)
// on an N x N patch, subdivision 0 (2 (N-1)^2 triangles), sun and sky, the bed below.
// Run: build/bin/render_bench [--threads N] [--part 1|2] (N for parts 2 and 3; 0: all
// cores; part 2 is the big frame with its overhead, 1 the ray throughput; default both)
#include <embree3/rtcore.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "author/author_run.h"
#include "author/scene.h"
#include "core/parallel.h"
#include "core/patch_source.h"
#include "render/camera.h"
#include "render/device.h"
#include "render/geometry.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/render.h"
#include "render/sampler.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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

double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

wc::PatchFrame wave(int n, int t) {
  wc::PatchFrame f(n, n);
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
  return f;
}

wc::Scene water_scene(int n, int frames) {
  wc::Scene sc;
  sc.file = "render_bench.json";
  sc.name = "render_bench";
  sc.fps = 25;
  sc.frames = {1, frames};
  std::vector<wc::PatchFrame> fr;
  for (int t = 1; t <= frames; ++t) fr.push_back(wave(n, t));
  sc.surface.source = std::make_shared<wc::MemoryPatchSource>(std::move(fr), 25.0);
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

// The bare reference: the same mesh and bed in a plain static Embree scene.
struct BareScene {
  RTCScene scene = nullptr;
  BareScene(const wc::EmbreeDevice& dev, const wc::Mesh& m, float ground_z) {
    scene = rtcNewScene(dev.get());
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    add(dev, m.position, m.triangles);
    const float L = 1e4f;
    add(dev, {{-L, -L, ground_z}, {L, -L, ground_z}, {L, L, ground_z}, {-L, L, ground_z}},
        {{0, 1, 2}, {0, 2, 3}});
    rtcCommitScene(scene);
    dev.check("bare scene");
  }
  ~BareScene() { rtcReleaseScene(scene); }
  void add(const wc::EmbreeDevice& dev, const std::vector<wc::Vec3f>& p,
           const std::vector<std::array<int, 3>>& tri) {
    RTCGeometry g = rtcNewGeometry(dev.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, p.size()));
    std::memcpy(v, p.data(), p.size() * 12);
    auto* ix = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, tri.size()));
    std::memcpy(ix, tri.data(), tri.size() * 12);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
  }
  RTCRayHit hit(const wc::Ray& r) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = r.o.x, rh.ray.org_y = r.o.y, rh.ray.org_z = r.o.z;
    rh.ray.dir_x = r.d.x, rh.ray.dir_y = r.d.y, rh.ray.dir_z = r.d.z;
    rh.ray.tnear = 0.f;
    rh.ray.tfar = r.tmax;
    rh.ray.time = r.time;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    return rh;
  }
  bool occluded(const wc::Ray& r) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray{};
    ray.org_x = r.o.x, ray.org_y = r.o.y, ray.org_z = r.o.z;
    ray.dir_x = r.d.x, ray.dir_y = r.d.y, ray.dir_z = r.d.z;
    ray.tnear = 0.f;
    ray.tfar = r.tmax;
    ray.time = r.time;
    ray.mask = ~0u;
    rtcOccluded1(scene, &ctx, &ray);
    return ray.tfar < 0.f;
  }
};

// Camera rays (one per pixel), then from every camera hit one cosine-distributed bounce and
// one shadow ray towards the sun.
struct RaySet {
  std::vector<wc::Ray> trace, shadow;
};

RaySet make_rays(const BareScene& bare, const wc::Camera& cam, const wc::Vec3f& to_sun) {
  RaySet rs;
  for (int y = 0; y < cam.height(); ++y)
    for (int x = 0; x < cam.width(); ++x) {
      wc::Sampler s(7, x, y, 0);
      const wc::Ray r = cam.generate(x + s.get1d(), y + s.get1d(), s.get2d(), 0.5f);
      rs.trace.push_back(r);
      const RTCRayHit h = bare.hit(r);
      if (h.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      wc::Vec3f n = wc::normalize(wc::Vec3f{h.hit.Ng_x, h.hit.Ng_y, h.hit.Ng_z});
      if (wc::dot(n, r.d) > 0) n = -n;
      const wc::Vec3f p = r.o + r.d * h.ray.tfar + n * 1e-4f;
      wc::Ray b;
      b.o = p;
      b.d = wc::normalize(wc::ShadingFrame(n).to_world(wc::sample_cosine_hemisphere(s.get2d())));
      rs.trace.push_back(b);
      wc::Ray sh;
      sh.o = p;
      sh.d = to_sun;
      rs.shadow.push_back(sh);
    }
  return rs;
}

template <typename F>
double mrays(std::size_t rays, F&& body) {
  const double t0 = thread_cpu_seconds();
  body();
  return double(rays) / (thread_cpu_seconds() - t0) * 1e-6;
}

void ray_throughput() {
  std::printf("== 1. rays per CPU-second, 1M-triangle water frame, one thread ==\n");
  wc::set_thread_count(1);
  const wc::Scene sc = water_scene(708, 1);
  wc::SurfaceAuthor author(sc);
  author.load(1);
  author.build();
  const wc::Mesh& mesh = author.mesh();
  wc::RenderSettings rs = settings(320, 180, 4);
  wc::EmbreeDevice dev;
  wc::SurfaceFrame sf;
  sf.mesh = &mesh;
  wc::World world(dev, sc, rs, 0.0);  // the water rests at z = 0; two time steps (shutter)
  world.update({sf}, {}, {});
  wc::RenderSettings still = rs;
  still.shutter = 0;
  wc::World world_still(dev, sc, still, 0.0);  // one time step: no motion blur
  world_still.update({sf}, {}, {});
  std::printf("triangles: %zu (water %zu)\n", world.triangle_count(), mesh.triangles.size());
  const BareScene bare(dev, mesh, world.ground_z());
  const wc::Camera cam(sc.camera, rs.width, rs.height);
  const wc::Vec3f to_sun = wc::normalize(-wc::Vec3f(sc.lights[0].direction));
  const RaySet rays = make_rays(bare, cam, to_sun);
  const std::size_t n = rays.trace.size() + rays.shadow.size();
  std::printf("rays: %zu traced + %zu shadow\n", rays.trace.size(), rays.shadow.size());
  unsigned sink = 0;
  auto through = [&](const wc::World& w) {
    return mrays(n, [&] {
      for (const wc::Ray& r : rays.trace) sink += w.intersect(r).prim_id;
      for (const wc::Ray& r : rays.shadow) sink += w.occluded(r);
    });
  };
  for (int rep = 0; rep < 2; ++rep) {  // the second round is the one reported (warm caches)
    const double bare_mr = mrays(n, [&] {
      for (const wc::Ray& r : rays.trace) sink += bare.hit(r).hit.primID;
      for (const wc::Ray& r : rays.shadow) sink += bare.occluded(r);
    });
    const double world_mr = through(world), still_mr = through(world_still);
    if (rep == 0) continue;
    std::printf("bare rtcIntersect1/rtcOccluded1 (static BVH):   %.3f Mrays/s\n", bare_mr);
    std::printf("renderer World::intersect/occluded, motion blur: %.3f Mrays/s (%.0f%% of bare)\n",
                world_mr, 100 * world_mr / bare_mr);
    std::printf("renderer World::intersect/occluded, shutter 0:   %.3f Mrays/s (%.0f%% of bare)\n",
                still_mr, 100 * still_mr / bare_mr);
    // The frame's path tracing alone (render_tiles, the renderer's tile loop), on the worlds
    // above: camera, shading, next-event estimation, MIS, film.
    const wc::LightSet lights(sc);
    const auto style = wc::make_style("photoreal");
    wc::WaterOptics water;
    water.sigma_a = wc::Rgb(sc.environment.water_absorption);
    water.deep_colour = wc::Rgb(sc.environment.water_color);
    water.ior = float(sc.environment.water_ior);
    water.ambient = wc::downwelling_radiance(lights, {0, 0, 1});
    for (int k = 0; k < 2; ++k) {
      const wc::RenderSettings& r = k == 0 ? rs : still;
      const wc::World& w = k == 0 ? world : world_still;
      const auto direct = wc::make_direct_light(r.caustics, w, lights, water);
      const wc::FrameView view{w, lights, cam, r, *style, *direct, water, sc.fps, 1};
      wc::Film film;
      const double c0 = thread_cpu_seconds();
      const wc::RenderStats st = wc::render_tiles(view, film, "");
      const double cpu = thread_cpu_seconds() - c0;
      const double mr = double(st.rays) / cpu * 1e-6;
      std::printf(
          "renderer full path tracing, shutter %.1f (%dx%d, %d spp): %.3f Mrays/s (%.0f%% of "
          "bare; %llu rays, %.2f CPU s; shading, sampling and film included)\n",
          r.shutter, r.width, r.height, r.spp, mr, 100 * mr / bare_mr, (unsigned long long)st.rays,
          cpu);
    }
  }
  if (sink == 42) std::printf(" ");
}

void big_frame(int threads) {
  wc::set_thread_count(threads);
  std::printf("== 2./3. 2M-triangle frame, 640x360, 16 spp, %s threads ==\n",
              threads ? std::to_string(threads).c_str() : "all");
  const double rss0 = peak_rss_mb();
  const auto t_setup = Clock::now();
  const wc::Scene sc = water_scene(1001, 3);
  const wc::RenderSettings rs = settings(640, 360, 16);
  wc::FrameRenderer fr(sc, rs);
  const double setup = seconds_since(t_setup);
  const fs::path out = fs::temp_directory_path() / ("render_bench_" + std::to_string(::getpid()));
  fs::create_directories(out);
  for (int t = 1; t <= 2; ++t) {
    wc::Film film;
    const double c0 = process_cpu_seconds();
    const wc::RenderStats st = fr.render(t, film);
    const double cpu = process_cpu_seconds() - c0;
    const double overhead = fr.last_frame_overhead_seconds();
    const auto t_write = Clock::now();
    wc::write_film(film, out / ("frame." + std::to_string(t) + ".exr"), {});
    const double write = seconds_since(t_write);
    const double samples = double(st.samples) / st.seconds * 1e-6;
    std::printf(
        "frame %d: render %.2f s wall, %.2f CPU s in all (%.3f M camera samples/s wall, %.3f "
        "per CPU-second; %.3f Mrays/s wall); authoring + BVH %s %.3f s, EXR %.3f s: overhead "
        "%.1f%% of the render (wall)\n",
        t, st.seconds, cpu, samples, double(st.samples) / cpu * 1e-6, st.mrays_per_second(),
        t == 1 ? "build" : "refit", overhead, write, 100 * (overhead + write) / st.seconds);
  }
  std::printf(
      "set-up (patch in memory, device, first BVH build) %.2f s; peak RSS %.0f MB "
      "(%.0f MB before)\n",
      setup, peak_rss_mb(), rss0);
  fs::remove_all(out);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 0, part = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--part") == 0 && i + 1 < argc) {
      part = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: render_bench [--threads N] [--part 1|2]\n");
      return 2;
    }
  }
  try {
    // The big frame first: its peak RSS is then the process's.
    if (part != 1) big_frame(threads);
    if (part != 2) ray_throughput();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
