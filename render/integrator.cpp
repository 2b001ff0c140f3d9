// The tile loop and the path tracer (see integrator.h; pbrt-v4 integrators.cpp, PathIntegrator).
#include "render/integrator.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/parallel.h"
#include "core/progress.h"
#include "render/adaptive.h"
#include "render/bsdf.h"
#include "render/camera.h"
#include "render/geometry.h"
#include "render/lights.h"
#include "render/sampler.h"
#include "render/water_edge.h"

namespace wc {

namespace {

// The water's own material at a hit: the foam layer with probability foam, else the dielectric.
const Bsdf& water_material(const World& w, const SurfaceHit& h, float u) {
  return u < h.foam ? w.foam() : w.water();
}

// render.clamp (Cycles' sample clamp, kernel film_clamp_light): a contribution whose
// components sum past `limit` scaled down to that sum, its hue kept; 0: off.
Rgb clamp_contribution(const Rgb& c, float limit) {
  if (limit <= 0.f) return c;
  const float sum = std::abs(c.x) + std::abs(c.y) + std::abs(c.z);
  return sum > limit ? c * (limit / sum) : c;
}

}  // namespace

constexpr int kCameraDraws = 3, kVertexDraws = 6;

namespace {

// A path's state between two vertices.
struct PathState {
  Rgb beta{1, 1, 1};
  bool specular = true;   // the last bounce was a delta lobe (or the camera)
  float last_pdf = 0.f;   // solid-angle pdf of the last BSDF sample
  bool in_water = false;  // the camera is in the air
  int body = -1;          // in the water: the surface whose water it is (render/water_edge.h)
  bool crossed = false;   // crossed the water by refraction since the last diffuse vertex
  bool any_diffuse = false;
  // The specular bounces since the last diffuse vertex: 0 none, 1 exactly one, a reflection
  // off the water's air side through which next-event estimation at that vertex connects the
  // lights in `leave_out` (DirectLight::reflection_connected_lights, caustics "manifold"),
  // 2 others.
  int reflection_chain = 0;
  std::uint64_t leave_out = 0;  // with reflection_chain 1: bit i, light i is NEE's alone
  bool air_vertex = false;      // the last diffuse vertex lies in the air, not on the water
  SurfacePoint air_point;       // that vertex (with air_vertex)
  // The radiance scaling of the refractions so far (eta^2 per entry into the water, 1/eta^2
  // per exit): Russian roulette reads beta * eta_scale, the throughput without it (pbrt-v4's
  // etaScale, Mitsuba 3's eta), so a path under water is not cut for the 1/eta^2 that the
  // n-squared law puts on its radiance and that it gets back on its way out.
  // Also 1 / the lobe's probability of a split (continue_path: both lobes of the water
  // followed at the camera's hit), so a branch is rouletted as the path that chose it.
  float eta_scale = 1.f;
};

// The state after a BSDF sample `bs` at `hit` (scaled by `scale`: the lobe's probability when
// both lobes of the water are followed), the next ray in `ray`; false: the path ends (Russian
// roulette).
// connected: the lights that next-event estimation at the last (air) vertex connects through
// a reflection here off the water's air side (DirectLight::reflection_connected_lights).
bool follow_sample(PathState& s, const BsdfSample& bs, float scale, const SurfaceHit& hit,
                   bool interface, int depth, const RenderSettings& rs, float ior, Sampler& sampler,
                   Ray& ray, std::uint64_t connected = 0) {
  const bool was_in_water = s.in_water;
  s.beta = s.beta * bs.weight * scale;
  s.eta_scale /= scale;
  s.specular = bs.specular;
  s.last_pdf = bs.pdf;
  if (bs.specular && s.any_diffuse) {
    s.reflection_chain = s.reflection_chain == 0 && connected != 0 && !bs.transmitted ? 1 : 2;
    s.leave_out = s.reflection_chain == 1 ? connected : 0;
  }
  if (interface && bs.transmitted) {
    s.in_water = dot(bs.wi, hit.sp.ng) < 0.f;
    s.body = s.in_water ? hit.surface : -1;
    s.eta_scale *= s.in_water ? ior * ior : 1.f / (ior * ior);
    if (s.any_diffuse) s.crossed = true;
  }
  if (!bs.specular) {
    s.any_diffuse = true;
    s.crossed = false;
    s.reflection_chain = 0;
    s.leave_out = 0;
    s.air_vertex = !was_in_water && !interface && hit.kind != SurfaceKind::Water;
    s.air_point = hit.sp;
  }
  if (depth + 1 >= rs.rr_depth) {  // Russian roulette
    const float q = std::max(0.05f, 1.f - max_component(s.beta) * s.eta_scale);
    if (sampler.get1d() < q) return false;
    s.beta *= 1.f / (1.f - q);
  }
  ray.o = offset_origin(hit.sp, bs.wi);
  ray.d = bs.wi;
  ray.tmax = std::numeric_limits<float>::infinity();
  return true;
}

// The radiance along `ray` from vertex `depth` on, the path's state `s` before it.
Rgb continue_path(const FrameView& view, Ray ray, Sampler& sampler, FirstHit& first,
                  std::uint64_t& rays, const SurfaceHit* camera_hit, PathState s, int depth0) {
  const World& world = view.world;
  const RenderSettings& rs = view.settings;
  const WaterOptics& water = view.water;
  Rgb L;
  const float limit = float(rs.clamp);
  for (int depth = depth0;; ++depth) {
    // Each vertex's draws (foam, light choice, light point, lobe, direction, roulette) from
    // its own fixed range of dimensions, after the camera's (render_pixel).
    sampler.seek(std::uint32_t(kCameraDraws + depth * kVertexDraws));
    ++rays;
    // Camera hits in full (the AOVs read the velocity); later vertices without it.
    SurfaceHit hit = depth > 0    ? world.intersect_shading(ray)
                     : camera_hit ? *camera_hit
                                  : world.intersect(ray);
    if (s.in_water) {  // a segment that leaves the footprint sideways (render/water_edge.h)
      const SegmentEnd what = !hit.valid                       ? SegmentEnd::Nothing
                              : hit.kind != SurfaceKind::Water ? SegmentEnd::Opaque
                              : dot(ray.d, hit.sp.ng) > 0.f    ? SegmentEnd::LeavesWater
                                                               : SegmentEnd::EntersWater;
      const float rest = water.rest_level_of(s.body);
      const EdgeCrossing e = water_edge_exit(ray.o, ray.d, rest, hit.distance, what);
      if (e.kind == EdgeExit::Continuation)
        hit = continuation_hit(ray, e.t, rest, s.body, world.rest_z());
      else if (e.kind == EdgeExit::Air)
        s.in_water = false;
    }
    if (s.in_water) {  // Beer–Lambert over the segment, and the deep water's in-scattering
      const Rgb t = absorb(water.sigma_a, hit.distance);
      L += clamp_contribution(s.beta * (1.f - t) * (water.deep_colour * water.ambient), limit);
      s.beta *= t;
    }
    if (depth == 0) first.hit = hit;
    if (!hit.valid) {
      const bool counted = !s.crossed || view.direct.counts_light_through_water();
      if (counted && !view.lights.empty()) {
        // Each light weighted against the BSDF sample by NEE's density for it (the one
        // strategy, LightSet::strategy_pdf); after one reflection off the water that NEE
        // connects a light through, that light is NEE's alone.
        Rgb le = view.lights.escaped_mis(ray.d, s.last_pdf, s.specular,
                                         s.reflection_chain == 1 ? s.leave_out : 0);
        if (s.in_water) le *= water.ior * water.ior;  // radiance / n^2 is conserved
        L += clamp_contribution(s.beta * le, limit);
      }
      break;
    }
    const bool is_water = hit.kind == SurfaceKind::Water;
    const Bsdf& own = is_water ? water_material(world, hit, sampler.get1d()) : *hit.material;
    const Bsdf& bsdf = view.style.material(hit, own);
    const bool interface = is_water && &bsdf == &world.water();
    if (depth == 0) first.albedo = bsdf.albedo(hit.sp);
    if (depth >= rs.max_depth) break;
    const Vec3f wo = -ray.d;
    if (!bsdf.is_specular()) {
      const float us = sampler.get1d();
      const Vec2f ul = sampler.get2d();
      const Rgb d =
          view.direct.estimate({hit, bsdf, wo, ray.time, s.in_water, s.body}, us, ul, rays);
      L += clamp_contribution(s.beta * d, limit);
    }
    const float uc = sampler.get1d();
    const Vec2f u2 = sampler.get2d();
    if (depth == 0 && interface) {
      // The camera's first hit on the water: both lobes followed, each weighted by its
      // probability (Fresnel's F and 1 - F), instead of one chosen with that probability —
      // the expectation over the choice, so unbiased, without the variance of a pixel's
      // samples being either the reflected sky or the bed seen through the water.
      const BsdfSample r = bsdf.sample(wo, hit.sp, 0.f, u2);
      const BsdfSample t = bsdf.sample(wo, hit.sp, std::nextafter(1.f, 0.f), u2);
      if (r.transmitted != t.transmitted) {    // both lobes exist (not total reflection)
        if (r.valid && !is_black(r.weight)) {  // the reflection, on a copy of the sampler
          PathState sr = s;
          Ray rr = ray;
          Sampler su = sampler;
          if (follow_sample(sr, r, r.pdf, hit, interface, depth, rs, water.ior, su, rr))
            L += continue_path(view, rr, su, first, rays, nullptr, sr, depth + 1);
        }
        if (!t.valid || is_black(t.weight)) break;
        // The refraction goes on as a path of its own, with the draws it would have had.
        if (!follow_sample(s, t, t.pdf, hit, interface, depth, rs, water.ior, sampler, ray)) break;
        continue;
      }
    }
    const BsdfSample bs = bsdf.sample(wo, hit.sp, uc, u2);
    if (!bs.valid || is_black(bs.weight)) break;
    const std::uint64_t connected =
        s.air_vertex && s.reflection_chain == 0 && !s.in_water && interface && bs.specular &&
                !bs.transmitted && dot(wo, hit.sp.ng) > 0.f
            ? view.direct.reflection_connected_lights(hit, s.air_point, ray.time)
            : 0;
    if (!follow_sample(s, bs, 1.f, hit, interface, depth, rs, water.ior, sampler, ray, connected))
      break;
  }
  return L;
}

}  // namespace

Rgb trace_path(const FrameView& view, Ray ray, Sampler& sampler, FirstHit& first,
               std::uint64_t& rays, const SurfaceHit* camera_hit) {
  return continue_path(view, ray, sampler, first, rays, camera_hit, PathState{}, 0);
}

namespace {

struct PixelAcc {
  Rgb beauty, albedo;
  Vec3f normal;
  float cover = 0;  // samples (of the finite ones) whose camera ray hit geometry
  float foam = 0, z = kNoHitZ;
  float mx = 0, my = 0;
};

// The first hit's screen motion in pixels per frame: its position one frame later projected.
Vec2f screen_motion(const Camera& cam, const SurfaceHit& h, double fps) {
  if (!h.valid) return {};
  const Vec3f next = h.sp.p + h.velocity * float(1.0 / fps);
  float x0, y0, x1, y1;
  if (!cam.project(h.sp.p, x0, y0) || !cam.project(next, x1, y1)) return {};
  return {x1 - x0, y1 - y0};
}

// Renders pixel (x, y) into the film; returns the samples it took (render.spp, or fewer under
// render.adaptive: checked at next_adaptive_check's counts, the packets cut to end there).
int render_pixel(const FrameView& v, const FilterSampler& filter, int x, int y, Film& film,
                 std::uint64_t& rays) {
  const RenderSettings& rs = v.settings;
  const bool primary = v.style.kind() == StyleKind::PrimaryHit;
  const bool sobol = rs.sampler == SamplerChoice::Sobol ||
                     (rs.sampler == SamplerChoice::Style && v.style.low_discrepancy());
  const SampleSequence seq = sobol ? SampleSequence::Sobol : SampleSequence::Independent;
  const ShadeContext ctx{v.world, v.lights, v.camera, rs, v.frame};
  PixelAcc acc;
  int good = 0;
  // Path traced: the camera rays of up to kPacket samples at once (one Embree packet, the same
  // hits as one at a time: CameraPacket.SameHitsAsSingleRays); then each sample's path in
  // sample order, with its own sampler stream as if traced alone. Primary-hit styles compare
  // their camera hit with single rays of their own (wireframe): one ray at a time.
  constexpr int kPacket = 16;
  const int packet = primary ? 1 : kPacket;
  Sampler samplers[kPacket];
  Ray cam[kPacket];
  SurfaceHit cam_hit[kPacket];
  const bool adaptive = rs.adaptive_threshold > 0;
  PixelError err;
  int taken = 0, check = adaptive ? next_adaptive_check(0, rs.adaptive_min_spp, rs.spp) : rs.spp;
  for (int i0 = 0, batch = 0; i0 < rs.spp; i0 += batch) {
    if (adaptive && i0 == check) {
      if (adaptive_converged(err, rs.adaptive_threshold, rs.adaptive_min_spp)) break;
      check = next_adaptive_check(i0, rs.adaptive_min_spp, rs.spp);
    }
    batch = std::min({packet, rs.spp - i0, check - i0});
    taken = i0 + batch;
    for (int j = 0; j < batch; ++j) {
      // The camera's draws first: the pixel position and the lens as 2-D pairs, the time as
      // a 1-D one, so under Sobol the first bounce is stratified in each.
      Sampler& s = samplers[j] = Sampler(rs.seed, x, y, i0 + j, seq);
      const Vec2f up = s.get2d();
      const float dx = filter.sample(up.x), dy = filter.sample(up.y);
      const Vec2f lens = s.get2d();
      const float time = rs.shutter > 0 ? s.get1d() : 0.5f;
      cam[j] = v.camera.generate(float(x) + 0.5f + dx, float(y) + 0.5f + dy, lens, time);
    }
    v.world.intersect_packet(cam, batch, cam_hit);
    for (int j = 0; j < batch; ++j) {
      Sampler& s = samplers[j];
      const Ray& ray = cam[j];
      FirstHit first;
      Rgb L;
      if (primary) {
        ++rays;
        first.hit = cam_hit[j];
        if (first.hit.valid) {
          const Bsdf& own =
              first.hit.kind == SurfaceKind::Water ? v.world.water() : *first.hit.material;
          first.albedo = own.albedo(first.hit.sp);
        }
        L = v.style.shade(ctx, ray, first.hit, s);
      } else {
        L = trace_path(v, ray, s, first, rays, &cam_hit[j]);
      }
      // A transparent background: a camera ray that escapes adds nothing (alpha 0 there, the
      // beauty premultiplied by the coverage).
      if (rs.transparent_background && !first.hit.valid) L = Rgb{};
      // A sample that is not finite (a numerical accident) is dropped, not averaged in.
      if (std::isfinite(L.x) && std::isfinite(L.y) && std::isfinite(L.z)) {
        acc.beauty += L;
        acc.cover += first.hit.valid ? 1.f : 0.f;
        ++good;
        if (adaptive) err.add(L);
      }
      const SurfaceHit& h = first.hit;
      if (h.valid) {
        Vec3f n = h.sp.n;
        if (dot(n, ray.d) > 0) n = -n;  // the side the camera sees
        acc.normal += n;
        acc.albedo += first.albedo;
        acc.foam += h.foam;
        acc.z = std::min(acc.z, h.distance);
        const Vec2f m = screen_motion(v.camera, h, v.fps);
        acc.mx += m.x, acc.my += m.y;
      }
    }
  }
  const float inv = 1.f / float(taken);
  const std::size_t k = film.index(x, y);
  if (adaptive) {
    film.samples[k] = float(taken);
    film.error[k] = float(relative_error(err));
  }
  film.beauty[k] = good ? acc.beauty * (1.f / float(good)) : Rgb{};
  film.alpha[k] = !rs.transparent_background ? 1.f : good ? acc.cover / float(good) : 0.f;
  film.z[k] = acc.z;
  film.normal[k] = normalize(acc.normal, Vec3f{0, 0, 0});
  film.albedo[k] = acc.albedo * inv;
  film.foam[k] = acc.foam * inv;
  film.motion[k] = {acc.mx * inv, acc.my * inv};
  return taken;
}

}  // namespace

RenderStats render_tiles(const FrameView& v, Film& film, const std::string& title) {
  const Stopwatch sw;
  const RenderSettings& rs = v.settings;
  film = Film(rs.width, rs.height);
  film.transparent = rs.transparent_background;
  if (rs.adaptive_threshold > 0) {
    film.samples.assign(film.beauty.size(), 0.f);
    film.error.assign(film.beauty.size(), 0.f);
  }
  const FilterSampler filter(rs.filter, float(rs.filter_radius));
  const int T = std::max(1, rs.tile);
  const int tx = (rs.width + T - 1) / T, ty = (rs.height + T - 1) / T;
  const int tiles = tx * ty;
  std::atomic<std::uint64_t> rays{0}, samples{0};
  std::unique_ptr<Progress> progress;
  if (!title.empty())
    progress = std::make_unique<Progress>(title, tiles, ProgressOptions{"tiles", "Mrays/s", 1e-6});
  parallel_for(
      0, tiles,
      [&](int t0, int t1) {
        for (int t = t0; t < t1; ++t) {
          std::uint64_t local = 0, taken = 0;
          const int x0 = (t % tx) * T, y0 = (t / tx) * T;
          for (int y = y0; y < std::min(y0 + T, rs.height); ++y)
            for (int x = x0; x < std::min(x0 + T, rs.width); ++x)
              taken += std::uint64_t(render_pixel(v, filter, x, y, film, local));
          rays += local;
          samples += taken;
          if (progress) progress->update(1, local);
        }
      },
      1);
  if (progress) progress->done();
  const ShadeContext ctx{v.world, v.lights, v.camera, rs, v.frame};
  v.style.post_process(ctx, film);
  RenderStats st;
  st.seconds = sw.seconds();
  st.rays = rays.load();
  st.samples = samples.load();
  st.tiles = tiles;
  return st;
}

}  // namespace wc
