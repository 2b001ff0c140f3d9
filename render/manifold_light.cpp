// Caustics "manifold": next-event estimation through the water's surface (see manifold_light.h).
#include "render/manifold_light.h"

#include <cmath>
#include <cstring>

#include "render/bsdf.h"
#include "render/geometry.h"
#include "render/lights.h"
#include "render/manifold_solver.h"
#include "render/next_event.h"
#include "render/sampler.h"
#include "render/water_edge.h"

namespace wc {

namespace {

// Bernoulli trials before giving up (counted 0: a bias). The expected trials a connection are
// at most its number of solutions whatever the cap (a solution of probability p is found with
// p and then takes 1 / p trials), so the cap is set high: with 64 the folded bed of
// Manifold.AgreesWithPathTracingWhereTheCausticFolds lost 1% of its light (12 cut estimates in
// 0.66 M connections, each worth 64 and more), and 19% with a seed disc three times as large.
constexpr int kMaxTrials = 1000;
// The probability of the random part of a connection (manifold_light.h), drawn with the
// vertex's light-choice number (u_select, unused otherwise), which then seeds its draws.
constexpr float kRandomPart = 0.25f;
// The same for a reflection connection (render/manifold_light.h): taken every time.
constexpr float kRandomPartReflection = 1.0f;

std::uint64_t mix(std::uint64_t h, float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xbf58476d1ce4e5b9ull;
  return h ^ (h >> 29);
}

struct Counts {
  std::uint64_t connections = 0, solves = 0, converged = 0, iterations = 0, solutions = 0,
                trials = 0, capped = 0, first = 0, first_converged = 0;
};

class ManifoldLight final : public DirectLight {
 public:
  ManifoldLight(const World& w, const LightSet& l, const WaterOptics& o)
      : world_(w), lights_(l), water_(o), off_(Caustics::Off, w, l, o) {}

  bool counts_light_through_water() const override { return false; }

  std::uint64_t reflection_connected_lights(const SurfaceHit& water, const SurfacePoint& x,
                                            float time) const override {
    if (water.kind != SurfaceKind::Water || water.surface < 0 ||
        water.surface >= world_.water_surfaces() || !world_.water_geometry(water.surface).grid())
      return 0;
    std::uint64_t m = 0;
    const std::size_t n = std::min<std::size_t>(lights_.lights().size(), 64);
    for (std::size_t i = 0; i < n; ++i) {
      const Light& light = *lights_.lights()[i];
      if (!light.is_compact() || !(lights_.strategy_pmf(i) > 0.f)) continue;
      // Only a sun can be reached by a BSDF-sampled ray (a point light is a delta).
      const LightSample c = light.sample(x.p, Vec2f{0.f, 0.f});
      if (std::isfinite(c.distance)) continue;
      SurfaceHit h;
      if (sun_mirror_hit(c.wi, x, time, h) && h.surface == water.surface)
        m |= std::uint64_t(1) << i;
    }
    return m;
  }

  Rgb estimate(const ShadingVertex& v, float u_select, Vec2f u,
               std::uint64_t& rays) const override {
    const bool below = v.in_water && v.hit.kind != SurfaceKind::Water && v.body >= 0 &&
                       v.body < world_.water_surfaces();
    if (!below) {
      if (v.in_water || v.hit.kind == SurfaceKind::Water)
        return off_.estimate(v, u_select, u, rays);
      // A vertex in the air: every light as "off" does, and the compact ones also through one
      // reflection off the water (off_surface below).
      Counts n;
      Rgb sum{};
      for (std::size_t i = 0; i < lights_.lights().size(); ++i) {
        sum += off_.estimate_one(i, v, u, rays);
        if (lights_.lights()[i]->is_compact()) sum += off_surface(i, v, u_select, u, n, rays);
      }
      if (n.connections) add(n, r_);
      return sum;
    }
    Counts n;
    Rgb sum{};
    // The one strategy (LightSet::strategy_pmf): every light once, the compact ones through
    // the surface (no MIS: BSDF paths through the water are not counted).
    for (std::size_t i = 0; i < lights_.lights().size(); ++i) {
      const Light& light = *lights_.lights()[i];
      sum += light.is_compact() ? through_surface(i, v, u_select, u, n, rays)
                                : off_.estimate_one(i, v, u, rays);
    }
    if (n.connections) add(n, c_);
    return sum;
  }

  // The refraction connections' (reflection false) or the reflection connections' statistics.
  ManifoldStats stats(bool reflection) const {
    const std::atomic<std::uint64_t>* c = reflection ? r_ : c_;
    ManifoldStats s;
    s.connections = c[0].load(), s.solves = c[1].load(), s.converged = c[2].load();
    s.iterations = c[3].load(), s.solutions = c[4].load(), s.trials = c[5].load();
    s.capped = c[6].load(), s.first = c[7].load(), s.first_converged = c[8].load();
    return s;
  }

 private:
  struct Target {
    ManifoldTarget t;
    Rgb Le;  // the sun's radiance over its pdf, or a point's intensity
    float distance;
  };

  static Target target(const LightSample& ls, const Vec3d& x) {
    Target l;
    l.t.directional = !std::isfinite(ls.distance);
    l.t.w = Vec3d(ls.wi);
    l.distance = ls.distance;
    if (l.t.directional) {
      l.Le = ls.L / ls.pdf;
    } else {
      l.t.y = x + Vec3d(ls.wi) * double(ls.distance);
      l.Le = ls.L * (ls.distance * ls.distance / ls.pdf);
    }
    return l;
  }

  void add(const Counts& n, std::atomic<std::uint64_t>* c) const {
    const std::uint64_t v[9] = {n.connections, n.solves, n.converged, n.iterations,     n.solutions,
                                n.trials,      n.capped, n.first,     n.first_converged};
    for (int i = 0; i < 9; ++i)
      if (v[i]) c[i].fetch_add(v[i], std::memory_order_relaxed);
  }

  // Newton from `seed`: a refraction (reflect false) or a reflection off the air side.
  // polish: to |C| < 1e-12 (ManifoldSolverOptions::polish), where the solution is compared.
  bool solve(const ManifoldSurface& s, const Vec3d& x, const Target& l, GridCoords seed,
             ManifoldSolution& out, Counts& n, bool reflect = false, bool polish = true) const {
    int it = 0;
    ++n.solves;
    ManifoldSolverOptions o;
    o.polish = polish;
    const bool ok =
        reflect ? solve_manifold(s, x, l.t, 1.0, seed, out, it, o) && is_reflection(out.at, x, l.t)
                : solve_manifold(s, x, l.t, water_.ior, seed, out, it, o) &&
                      is_refraction(out.at, x, l.t);
    n.iterations += std::uint64_t(it);
    n.converged += ok ? 1 : 0;
    return ok;
  }

  // The deterministic seed's solve, also counted apart.
  bool solve_first(const ManifoldSurface& s, const Vec3d& x, const Target& l, GridCoords seed,
                   ManifoldSolution& out, Counts& n, bool reflect = false) const {
    ++n.first;
    const bool ok = solve(s, x, l, seed, out, n, reflect, false);
    n.first_converged += ok ? 1 : 0;
    return ok;
  }

  Rgb through_surface(std::size_t i, const ShadingVertex& v, float u_select, Vec2f u, Counts& n,
                      std::uint64_t& rays) const {
    const WaterGeometry& wg = world_.water_geometry(v.body);
    if (!wg.grid()) return off_.estimate_one(i, v, u, rays);
    const SurfacePoint& sp = v.hit.sp;
    LightSample ls = lights_.lights()[i]->sample(sp.p, u);
    ls.pdf *= lights_.strategy_pmf(i);
    if (!(ls.pdf > 0.f) || is_black(ls.L) || !(ls.wi.z > 0.f)) return {};
    const float eta = water_.ior;
    const Vec3d x(sp.p);
    const Target l = target(ls, x);
    // The seed ray: the flat surface's refraction of the sun's direction, the straight line
    // to a point light.
    Vec3f ws = ls.wi;
    if (l.t.directional) {
      ws = {ls.wi.x / eta, ls.wi.y / eta, 0.f};
      ws.z = std::sqrt(std::max(0.f, 1.f - ws.x * ws.x - ws.y * ws.y));
    }
    Ray r;
    r.o = offset_origin(sp, ws);
    r.d = ws;
    r.time = v.time;
    ++rays;
    const SurfaceHit h = world_.intersect_shape(r);
    const SegmentEnd what = !h.valid                       ? SegmentEnd::Nothing
                            : h.kind != SurfaceKind::Water ? SegmentEnd::Opaque
                            : dot(ws, h.sp.ng) > 0.f       ? SegmentEnd::LeavesWater
                                                           : SegmentEnd::EntersWater;
    const float rest = water_.rest_level_of(v.body);
    const EdgeCrossing e = water_edge_exit(r.o, ws, rest, h.distance, what);
    ManifoldSolution s0;
    if (e.kind == EdgeExit::Continuation) {  // the flat continuation: one solution
      ++n.connections;
      const PlaneManifold plane(rest);
      const Vec3f q = r.o + ws * e.t;
      if (!solve_first(plane, x, l, {q.x, q.y}, s0, n)) return {};
      ++n.solutions;
      return connect(s0.at, x, l, v, rays);
    }
    // A vertex that is in the air after all (under a crest at the footprint's edge the seed
    // ray leaves sideways: render/water_edge.h), or whose line to the light meets no surface:
    // as "off", whose shadow ray follows the same edge rules.
    if (e.kind == EdgeExit::Air || (e.kind == EdgeExit::None && what == SegmentEnd::Nothing))
      return off_.estimate_one(i, v, u, rays);
    if (e.kind != EdgeExit::None || what != SegmentEnd::LeavesWater || h.surface != v.body)
      return {};
    ++n.connections;
    const GridManifold s(wg, v.time);
    const GridCoords g0 = s.coords(h.prim_id, h.bary.x, h.bary.y);
    Rgb sum{};
    const bool have0 = solve_first(s, x, l, g0, s0, n);
    if (have0) {
      ++n.solutions;
      sum += connect(s0.at, x, l, v, rays);
    }
    // The random part, taken with probability kRandomPart and then weighted by its inverse
    // (unbiased; on the lake the deterministic seed finds the one solution of nearly every
    // connection): seeds uniform on a disc about g0 that holds every solution. A normal
    // tilted by alpha turns the refracted direction by at most (eta cos theta_w - cos theta_a)
    // / eta alpha plus the change of that factor, under 1.2 alpha at any incidence; so a
    // solution lies within 1.2 alpha_max (the frame's steepest normal) of the seed ray's
    // direction, between the surface's lowest and highest points: at most (top - bottom)
    // tan theta0 + H (tan(theta0 + 1.2 alpha_max) - tan theta0) from the seed point
    // horizontally, H the top's height above x.
    if (u_select >= kRandomPart) return sum;
    const double theta0 = std::acos(std::clamp(double(ws.z), -1.0, 1.0));
    const double radius = seed_disc_radius(wg.max_z(), wg.min_z(), x.z, theta0, wg.max_slope()) /
                          s.spacing(g0.x, g0.y);
    return sum + other_solutions(s, x, l, g0, radius, have0 ? &s0 : nullptr, u_select, u, v, n,
                                 rays, false);
  }

  // The random part of a connection (taken where u_select < kRandomPart): one seed uniform on
  // the disc of `radius` (grid units) about g0; where it converges to a solution s1 other than
  // s0 (nullptr: none), s1 weighted by K / kRandomPart, K the Bernoulli trials until a seed of
  // the same disc converges to s1 again (SMS's unbiased estimate of 1 / p(s1)).
  Rgb other_solutions(const ManifoldSurface& s, const Vec3d& x, const Target& l, GridCoords g0,
                      double radius, const ManifoldSolution* s0, float u_select, Vec2f u,
                      const ShadingVertex& v, Counts& n, std::uint64_t& rays, bool reflect) const {
    const SurfacePoint& sp = v.hit.sp;
    const float q = reflect ? kRandomPartReflection : kRandomPart;
    std::uint64_t key = mix(mix(mix(mix(0x6d616e69666f6c64ull, u_select / q), u.x), u.y), v.time);
    key = mix(key, sp.p.x + sp.p.y);
    Sampler rng(key, 0, 0, 0);
    auto draw = [&] {
      const Vec2f d = sample_uniform_disk(rng.get2d());
      return GridCoords{g0.x + radius * d.x, g0.y + radius * d.y};
    };
    auto same = [](const ManifoldSolution& a, const ManifoldSolution& b) {
      return std::fabs(a.g.x - b.g.x) < 1e-3 && std::fabs(a.g.y - b.g.y) < 1e-3;
    };
    // s0 (solved without polishing) polished where it is compared: Newton from itself.
    ManifoldSolution p0;
    if (s0) {
      int it = 0;
      if (!solve_manifold(s, x, l.t, reflect ? 1.0 : water_.ior, s0->g, p0, it)) p0 = *s0;
      n.iterations += std::uint64_t(it);
    }
    ManifoldSolution s1;
    if (!solve(s, x, l, draw(), s1, n, reflect) || (s0 && same(s1, p0))) return {};
    ++n.solutions;
    const Rgb c1 = connect(s1.at, x, l, v, rays, reflect);
    if (is_black(c1)) return {};
    for (int k = 1; k <= kMaxTrials; ++k) {
      ++n.trials;
      ManifoldSolution t;
      if (solve(s, x, l, draw(), t, n, reflect) && same(t, s1)) return c1 * (float(k) / q);
    }
    ++n.capped;
    return {};
  }

  // The contribution of the solution at m, if both segments x - p and p - light are clear:
  // a refraction f L T G exp(-sigma |x - p|), T = 1 - F; a reflection (reflect) f L F
  // (1 - foam) G, no absorption (both segments in the air), the foam layer taking its share
  // of the surface as in the path tracer (integrator.cpp water_material). F is Fresnel's
  // reflectance at the light's angle to the smooth normal; G the chain's geometry term with
  // the refraction's eta, or 1 for a reflection.
  Rgb connect(const ManifoldPoint& m, const Vec3d& x, const Target& l, const ShadingVertex& v,
              std::uint64_t& rays, bool reflect = false) const {
    const SurfacePoint& sp = v.hit.sp;
    const Vec3f p(m.p);
    const Vec3f to_p = p - sp.p;
    const float dist = length(to_p);
    if (!(dist > 0.f)) return {};
    const Vec3f wi = to_p / dist;
    const Rgb f = v.bsdf.f(v.wo, wi, sp);
    if (is_black(f)) return {};
    const Vec3d wl = l.t.directional ? l.t.w : normalize(l.t.y - m.p);
    const float F = fresnel_dielectric(float(dot(wl, normalize(m.n))), water_.ior);
    const float share = reflect ? F * float(1.0 - std::clamp(m.foam, 0.0, 1.0)) : 1.f - F;
    const ShadingFrame fr(sp.ng);
    const double G =
        manifold_geometry(m, x, Vec3d(fr.s), Vec3d(fr.t), l.t, reflect ? 1.0 : water_.ior);
    if (!(G > 0.0) || !std::isfinite(G) || !(share > 0.f)) return {};
    if (!segments_clear(sp, wi, m, wl, l, v.time, rays)) return {};
    if (reflect) return f * l.Le * float(share * G);
    return f * l.Le * absorb(water_.sigma_a, dist) * float(share * G);
  }

  // Light i reflected off a water surface onto v, a vertex in the air: the seed ray from x
  // towards the light's mirror image in the flat water (for the sun the mirrored direction,
  // for a point light its image in the rest plane of each surface) gives g0 where it meets
  // the surface from above; Newton on the reflection constraint (eta = 1) from there, the
  // other solutions by the same random part as a refraction's, within the disc
  // reflection_disc_radius bounds.
  Rgb off_surface(std::size_t i, const ShadingVertex& v, float u_select, Vec2f u, Counts& n,
                  std::uint64_t& rays) const {
    const SurfacePoint& sp = v.hit.sp;
    LightSample ls = lights_.lights()[i]->sample(sp.p, u);
    ls.pdf *= lights_.strategy_pmf(i);
    // A sun below the horizon reflects nothing up; a point light need only be above the water
    // (is_reflection), not above x.
    if (!(ls.pdf > 0.f) || is_black(ls.L) || (!std::isfinite(ls.distance) && !(ls.wi.z > 0.f)))
      return {};
    const Vec3d x(sp.p);
    const Target l = target(ls, x);
    if (l.t.directional) {
      // The seed ray towards the mirror image of the sun's centre (u = 0: the cone's axis),
      // not of the sampled direction, so that whether a connection is made depends on x alone
      // (reflection_connected_lights: the BSDF-sampled paths take the sun where none is).
      const Vec3f centre = lights_.lights()[i]->sample(sp.p, Vec2f{0.f, 0.f}).wi;
      SurfaceHit h;
      ++rays;
      if (!sun_mirror_hit(centre, sp, v.time, h)) return {};
      const Vec3f ws{centre.x, centre.y, -centre.z};
      return reflected(world_.water_geometry(h.surface), h, ws, x, l, u_select, u, v, n, rays);
    }
    Rgb sum{};
    // One seed ray per surface whose water x is above, towards the light's image in its rest
    // plane.
    for (int k = 0; k < world_.water_surfaces(); ++k) {
      const WaterGeometry& wg = world_.water_geometry(k);
      if (!wg.grid() || !(x.z > double(wg.min_z()))) continue;
      const float rest = water_.rest_level_of(k);
      if (!(sp.p.z > rest)) continue;
      const Vec3f y(l.t.y);
      const Vec3f ws = normalize(Vec3f{y.x, y.y, 2.f * rest - y.z} - sp.p);
      if (!(dot(ws, sp.ng) > 0.f)) continue;  // the mirror ray goes into x's own surface
      Ray r;
      r.o = offset_origin(sp, ws);
      r.d = ws;
      r.time = v.time;
      ++rays;
      const SurfaceHit h = world_.intersect_shape(r);
      if (h.valid && h.kind == SurfaceKind::Water && h.surface == k && dot(ws, h.sp.ng) < 0.f)
        sum += reflected(wg, h, ws, x, l, u_select, u, v, n, rays);
    }
    return sum;
  }

  // Where the ray from x towards the mirror image of the sun direction `to_sun` in flat water
  // first meets something: true with that hit in h when it is the air side of a water surface
  // that is a grid and has water below x (the one surface next-event estimation connects the
  // sun through by reflection, for both it and reflection_connected_lights).
  bool sun_mirror_hit(const Vec3f& to_sun, const SurfacePoint& sp, float time,
                      SurfaceHit& h) const {
    if (!(to_sun.z > 0.f)) return false;  // a sun below the horizon reflects nothing up
    bool any = false;
    for (int k = 0; k < world_.water_surfaces() && !any; ++k) {
      const WaterGeometry& wg = world_.water_geometry(k);
      any = wg.grid() && double(sp.p.z) > double(wg.min_z());
    }
    const Vec3f ws{to_sun.x, to_sun.y, -to_sun.z};
    if (!any || !(dot(ws, sp.ng) > 0.f)) return false;  // none below, or into x's own surface
    Ray r;
    r.o = offset_origin(sp, ws);
    r.d = ws;
    r.time = time;
    h = world_.intersect_shape(r);
    if (!h.valid || h.kind != SurfaceKind::Water || h.surface < 0 ||
        h.surface >= world_.water_surfaces())
      return false;
    const WaterGeometry& hg = world_.water_geometry(h.surface);
    return hg.grid() && double(sp.p.z) > double(hg.min_z()) && dot(ws, h.sp.ng) < 0.f;
  }

  // The solutions of one reflection connection seeded by the mirror ray's hit h on wg.
  Rgb reflected(const WaterGeometry& wg, const SurfaceHit& h, const Vec3f& ws, const Vec3d& x,
                const Target& l, float u_select, Vec2f u, const ShadingVertex& v, Counts& n,
                std::uint64_t& rays) const {
    ++n.connections;
    const GridManifold s(wg, v.time);
    const GridCoords g0 = s.coords(h.prim_id, h.bary.x, h.bary.y);
    ManifoldSolution s0;
    Rgb sum{};
    const bool have0 = solve_first(s, x, l, g0, s0, n, true);
    if (have0) {
      ++n.solutions;
      sum += connect(s0.at, x, l, v, rays, true);
    }
    if (u_select >= kRandomPartReflection) return sum;
    const double theta0 = std::acos(std::clamp(double(-ws.z), -1.0, 1.0));
    const double radius =
        reflection_disc_radius(wg.max_z(), wg.min_z(), x.z, theta0, wg.max_slope()) /
        s.spacing(g0.x, g0.y);
    return sum + other_solutions(s, x, l, g0, radius, have0 ? &s0 : nullptr, u_select, u, v, n,
                                 rays, true);
  }

  // The chain's two segments clear: x (sp) to the surface point m along wi, nothing in
  // between (the water's surface included: one refraction or reflection), and m to the light
  // along wl, from just off the surface on its normal's side (above it: the light's side).
  bool segments_clear(const SurfacePoint& sp, const Vec3f& wi, const ManifoldPoint& m,
                      const Vec3d& wl, const Target& l, float time, std::uint64_t& rays) const {
    const Vec3f p(m.p);
    Ray a;
    a.o = offset_origin(sp, wi);
    a.d = wi;
    a.time = time;
    a.tmax = length(p - a.o) * (1.f - 1e-3f);
    ++rays;
    if (world_.occluded(a)) return false;
    Ray b;
    const float scale = std::max({1.f, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    b.o = p + Vec3f(m.ng) * (1e-4f * scale);
    b.d = Vec3f(wl);
    b.time = time;
    b.tmax = l.t.directional ? INFINITY : float(length(l.t.y - Vec3d(b.o))) * (1.f - 1e-4f);
    ++rays;
    return !world_.occluded(b);
  }

  const World& world_;
  const LightSet& lights_;
  WaterOptics water_;
  NextEvent off_;
  mutable std::atomic<std::uint64_t> c_[9] = {};  // refraction
  mutable std::atomic<std::uint64_t> r_[9] = {};  // reflection
};

}  // namespace

std::unique_ptr<DirectLight> make_manifold_light(const World& world, const LightSet& lights,
                                                 const WaterOptics& water) {
  return std::make_unique<ManifoldLight>(world, lights, water);
}

ManifoldStats manifold_stats(const DirectLight& d) {
  if (const auto* m = dynamic_cast<const ManifoldLight*>(&d)) return m->stats(false);
  return {};
}

ManifoldStats manifold_reflection_stats(const DirectLight& d) {
  if (const auto* m = dynamic_cast<const ManifoldLight*>(&d)) return m->stats(true);
  return {};
}

}  // namespace wc
