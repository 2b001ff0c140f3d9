// Next-event estimation for the caustics modes (see direct_light.h).
#include "render/direct_light.h"

#include <cmath>

#include "core/error.h"
#include "render/bsdf.h"
#include "render/geometry.h"
#include "render/lights.h"
#include "render/manifold_light.h"
#include "render/next_event.h"
#include "render/sampler.h"
#include "render/shadow_filter.h"
#include "render/water_edge.h"

namespace wc {

Rgb absorb(const Rgb& s, float d) {
  auto one = [d](float sigma) { return sigma > 0.f ? std::exp(-sigma * d) : 1.f; };
  return {one(s.x), one(s.y), one(s.z)};
}

Vec3f offset_origin(const SurfacePoint& sp, const Vec3f& w) {
  const float m = std::max({1.f, std::fabs(sp.p.x), std::fabs(sp.p.y), std::fabs(sp.p.z)});
  const float eps = 2e-5f * m;
  return sp.p + sp.ng * (dot(w, sp.ng) >= 0.f ? eps : -eps);
}

namespace {

// A shadow ray crossing the water more often than this is taken as blocked (as the
// per-crossing loop's 32 traces were).
constexpr int kMaxCrossings = 31;

}  // namespace

NextEvent::NextEvent(Caustics mode, const World& w, const LightSet& l, const WaterOptics& o)
    : mode_(mode), world_(w), lights_(l), water_(o) {}

bool NextEvent::counts_light_through_water() const {
  return mode_ == Caustics::Path;
}

Rgb NextEvent::estimate(const ShadingVertex& v, float u_select, Vec2f u,
                        std::uint64_t& rays) const {
  // THE strategy (LightSet::strategy_pmf): every light sampled once (the scenes have a few
  // lights: a sun, the sky, a point or two). Choosing one light by power instead made a sunlit
  // diffuse plane under a sky binary-noisy (the sun picked in ~40% of the samples: 13% mean
  // per-pixel difference between two seeds at 16 spp on the test lake, clay style). The
  // BSDF-sampled rays that escape are weighted against the same densities (integrator.cpp,
  // LightSet::escaped_mis), so MIS stays unbiased.
  (void)u_select;
  Rgb sum{};
  for (std::size_t i = 0; i < lights_.lights().size(); ++i) sum += estimate_one(i, v, u, rays);
  return sum;
}

Rgb NextEvent::estimate_one(std::size_t i, const ShadingVertex& v, Vec2f u,
                            std::uint64_t& rays) const {
  const Light& light = *lights_.lights()[i];
  LightSample ls = light.sample(v.hit.sp.p, u);
  ls.pdf *= lights_.strategy_pmf(i);
  if (!(ls.pdf > 0.f) || is_black(ls.L)) return {};
  const Rgb f = v.bsdf.f(v.wo, ls.wi, v.hit.sp);
  if (is_black(f)) return {};
  bool crossed = false;
  const Rgb tr = transmittance(v, ls.wi, ls.distance, crossed, rays);
  if (is_black(tr)) return {};
  const float cos = std::fabs(dot(ls.wi, v.hit.sp.n));
  Rgb c = f * ls.L * tr * (cos / ls.pdf);
  // Light through the water is found by this strategy alone ("off"): no MIS there.
  if (!ls.delta && !crossed) c *= power_heuristic(ls.pdf, v.bsdf.pdf(v.wo, ls.wi, v.hit.sp));
  return c;
}

// Visibility from the vertex towards the light: 0 behind an opaque surface; through the
// water's surface ("off") the Fresnel transmittance of light arriving along -wi from outside,
// and Beer–Lambert over the length inside the water. A stretch inside the water that leaves
// its footprint sideways ends at the body's flat continuation (render/water_edge.h), which
// it crosses as a flat surface.
Rgb NextEvent::transmittance(const ShadingVertex& v, const Vec3f& wi, float dist, bool& crossed,
                             std::uint64_t& rays) const {
  Ray r;
  r.o = offset_origin(v.hit.sp, wi);
  r.d = wi;
  r.time = v.time;
  r.tmax = std::isfinite(dist) ? dist * (1.f - 1e-4f) : dist;
  if (mode_ == Caustics::Path) {
    ++rays;
    if (world_.occluded(r)) return {};
    if (!v.in_water) return {1, 1, 1};
    const EdgeCrossing e =
        water_edge_exit(r.o, wi, water_.rest_level_of(v.body), r.tmax, SegmentEnd::Nothing);
    // The continuation is a water surface: opaque to this mode's shadow rays.
    if (e.kind == EdgeExit::Continuation) return {};
    return e.kind == EdgeExit::Air ? Rgb{1, 1, 1} : inside_light({1, 1, 1}, r.tmax);
  }
  // "off": one rtcOccluded1 that passes the water and returns its crossings in order
  // (render/shadow_filter.h); an opaque surface before the light blocks it.
  ++rays;
  WaterCrossings xs;
  if (!world_.water_crossings(r, xs) || xs.count > kMaxCrossings) return {};
  bool inside = v.in_water;
  int body = v.body;
  Rgb t{1, 1, 1};
  float at = 0.f;  // the last crossing's distance
  // Inside, the stretch from `at` to the next crossing (or the light) may leave the body's
  // footprint sideways: then it crosses the flat continuation first, or was in the air.
  auto edge = [&](float end, SegmentEnd what) {
    if (!inside) return;
    const EdgeCrossing e =
        water_edge_exit(r.o + wi * at, wi, water_.rest_level_of(body), end - at, what);
    if (e.kind == EdgeExit::Air) {
      inside = false;
    } else if (e.kind == EdgeExit::Continuation) {
      t = through_surface(t, wi.z, e.t, true);
      crossed = true;
      inside = false;
      at += e.t;
    }
  };
  for (int k = 0; k < xs.count; ++k) {
    const WaterCrossing& h = xs.c[k];
    const bool down = dot(wi, h.geometric_normal()) < 0.f;  // crossing downward: entering
    edge(h.t, down ? SegmentEnd::EntersWater : SegmentEnd::LeavesWater);
    // The shadow ray does not bend: its direction is the light's direction in the air (the
    // sun's, the sky's), so the crossing transmits 1 - F of light arriving from the AIR at
    // the angle c between the ray and the normal, whichever way the ray crosses. (This is
    // also the Fresnel from the water side at the refracted angle: F is reciprocal.) The
    // water-side F at the unbent angle instead would treat the air direction as the one in
    // the water: zero past the critical angle, a bed black under a sun more than 48.6
    // degrees from the zenith (Physics.SunThroughAFlatSurfaceAtAnAngle pins the flat-surface
    // answer).
    const float c = std::min(1.f, std::fabs(dot(wi, h.shading_normal())));
    t = through_surface(t, c, h.t - at, inside);
    crossed = true;
    inside = down;
    if (down) body = world_.water_surface_of(h.geom);
    at = h.t;
    if (is_black(t)) return {};
  }
  edge(r.tmax, SegmentEnd::Nothing);
  if (is_black(t)) return {};
  const float rest = std::isfinite(r.tmax) ? std::max(0.f, r.tmax - at) : r.tmax;
  return inside ? inside_light(t, rest) : t;
}

// t through one crossing of the water's surface at cosine c between the (unbent) shadow ray
// and its normal, `len` past the last crossing: Beer–Lambert over that stretch when it lay
// inside, then 1 - F.
Rgb NextEvent::through_surface(Rgb t, float c, float len, bool inside) const {
  if (inside) {
    // Inside, light from that air direction travels along the refracted one, at cos_w from
    // the normal: over the same depth below the surface its path is c / cos_w of the
    // unbent segment (exact for a flat surface).
    const float sin2_w = (1.f - c * c) / (water_.ior * water_.ior);
    const float cos_w = std::sqrt(std::max(1e-12f, 1.f - sin2_w));
    t *= absorb(water_.sigma_a, len * (c / cos_w));
  }
  return t * (1.f - fresnel_dielectric(c, water_.ior));
}

// Light reached without leaving the water (past the surface's edge, below it): absorbed over
// the length, and its radiance is the environment's times ior^2 (the basic radiance L / n^2
// is what is conserved; docs/rendering.md "Water").
Rgb NextEvent::inside_light(const Rgb& t, float d) const {
  return t * absorb(water_.sigma_a, d) * (water_.ior * water_.ior);
}

std::unique_ptr<DirectLight> make_direct_light(Caustics mode, const World& world,
                                               const LightSet& lights, const WaterOptics& water) {
  if (mode == Caustics::Manifold) return make_manifold_light(world, lights, water);
  return std::make_unique<NextEvent>(mode, world, lights, water);
}

Rgb downwelling_radiance(const LightSet& lights, const Vec3f& p) {
  if (lights.empty()) return {};
  constexpr int N = 4096;
  Rgb sum;
  for (int i = 0; i < N; ++i) {
    Sampler s(0x5eedull, 0, 0, i);
    const float us = s.get1d();
    const LightSample ls = lights.sample(p, us, s.get2d());
    if (!(ls.pdf > 0.f) || ls.wi.z <= 0.f) continue;
    sum += ls.L * (ls.wi.z / ls.pdf);
  }
  return sum * (kInvPi / N);
}

}  // namespace wc
