// Caustics "manifold" (render/manifold_*.cpp, docs/rendering.md "Caustics"):
//   (1) Newton on an analytic wavy surface converges from the flat-water seed to the known
//       refraction point, for a sun and for a point light, and the generalised geometry term
//       equals the one from finite differences of re-solved chains;
//   (2) through flat water the bed's irradiance is the closed form E cos(theta) (1 - F(theta))
//       exp(-sigma d / cos theta_w) at 0, 30 and 60 degrees, exactly one solution a connection;
//   (3) unbiased: with a 10 degree sun over wavy water, where "path" converges, "manifold" and
//       "path" agree on the bed's mean within 2%, and the per-pixel RMSE between them falls as
//       1 / sqrt(spp) (no bias floor) over 64, 256 and 1024 spp.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "author/render_settings.h"
#include "author/scene.h"
#include "author/surface_author.h"
#include "core/patch_source.h"
#include "render/bsdf.h"
#include "render/device.h"
#include "render/geometry.h"
#include "render/manifold_light.h"
#include "render/manifold_solver.h"
#include "render/manifold_test_scenes.h"
#include "render/render.h"
#include "render/render_test_util.h"
#include "render/water_geometry.h"

namespace wc {
namespace {

using manifold_test::frame;
using manifold_test::kEta;
using manifold_test::kPiD;
using manifold_test::mean_luminance;
using manifold_test::sun;
using manifold_test::water_scene;

// z = A sin(k x) cos(k y), g = (x, y), exact derivatives and normal.
class WavySurface final : public ManifoldSurface {
 public:
  WavySurface(double a, double k) : a_(a), k_(k) {}
  bool eval(double x, double y, ManifoldPoint& m) const override {
    const double sx = std::sin(k_ * x), cx = std::cos(k_ * x);
    const double sy = std::sin(k_ * y), cy = std::cos(k_ * y);
    const double zx = a_ * k_ * cx * cy, zy = -a_ * k_ * sx * sy;
    const double zxx = -a_ * k_ * k_ * sx * cy, zyy = zxx, zxy = -a_ * k_ * k_ * cx * sy;
    m.p = {x, y, a_ * sx * cy};
    m.dp[0] = {1, 0, zx};
    m.dp[1] = {0, 1, zy};
    m.n = {-zx, -zy, 1};
    m.dn[0] = {-zxx, -zxy, 0};
    m.dn[1] = {-zxy, -zyy, 0};
    m.ng = normalize(m.n);
    return true;
  }
  double spacing(double, double) const override { return 1.0; }

 private:
  double a_, k_;
};

// The refraction of the downward direction d at unit normal n (up) into the water.
Vec3d refract_down(const Vec3d& d, const Vec3d& n, double eta) {
  const double r = 1.0 / eta, c = -dot(n, d);
  const double k = 1.0 - r * r * (1.0 - c * c);
  return normalize(d * r + n * (r * c - std::sqrt(k)));
}

// A light for the Newton tests: a sun up to max_deg from the zenith in any azimuth
// (directional), else a point light 3 units above p, up to half a unit off sideways.
ManifoldTarget random_light(std::mt19937& rng, std::uniform_real_distribution<double>& U,
                            bool directional, double max_deg, const Vec3d& p) {
  ManifoldTarget l;
  l.directional = directional;
  if (directional) {
    const double th = max_deg * kPiD / 180 * U(rng), ph = 2 * kPiD * U(rng);
    l.w = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
  } else {
    l.y = p + Vec3d{U(rng) - 0.5, U(rng) - 0.5, 3.0};
  }
  return l;
}

// (1) Random points on a wave of slope up to 0.31 (amplitude 0.05, wavelength 1), lit by a sun
// up to 40 degrees from the zenith or a point light 3 units up; x 0.3 below the point along the
// refracted ray (well inside the waves' focal distance of about 2: one solution).
TEST(Manifold, NewtonConvergesOnAWavySurfaceToTheRefractionPoint) {
  const WavySurface s(0.05, 2 * kPiD);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  int worst = 0;
  for (int i = 0; i < 40; ++i) {
    const double gx = 2 * U(rng), gy = 2 * U(rng);
    ManifoldPoint at;
    ASSERT_TRUE(s.eval(gx, gy, at));
    const Vec3d n = normalize(at.n);
    const ManifoldTarget l = random_light(rng, U, i % 2 == 0, 40.0, at.p);
    const Vec3d wl = l.directional ? l.w : normalize(l.y - at.p);
    const Vec3d down = refract_down(-wl, n, kEta);
    const Vec3d x = at.p + down * (0.3 / -down.z);
    // The seed: the flat-water refraction (sun) or the straight line (point) from x to z = 0.
    Vec3d ws = wl;
    if (l.directional) {
      ws = {wl.x / kEta, wl.y / kEta, 0};
      ws.z = std::sqrt(1 - ws.x * ws.x - ws.y * ws.y);
    }
    const Vec3d q = x + ws * (-x.z / ws.z);
    ManifoldSolution sol;
    int it = 0;
    ASSERT_TRUE(solve_manifold(s, x, l, kEta, {q.x, q.y}, sol, it)) << i;
    EXPECT_TRUE(is_refraction(sol.at, x, l));
    EXPECT_NEAR(sol.g.x, gx, 1e-5) << i;
    EXPECT_NEAR(sol.g.y, gy, 1e-5) << i;
    worst = std::max(worst, it);
    // The geometry term against finite differences: x moved by h along e1, e2, re-solved.
    const Vec3d e1{1, 0, 0}, e2{0, 1, 0};
    const double G = manifold_geometry(sol.at, x, e1, e2, l, kEta);
    const double h = 1e-5;
    Vec3d dp[2];
    const Vec3d e[2] = {e1, e2};
    for (int k = 0; k < 2; ++k) {
      ManifoldSolution a, b;
      ManifoldSolverOptions tight;
      tight.tolerance = 1e-12;
      ASSERT_TRUE(solve_manifold(s, x + e[k] * h, l, kEta, sol.g, a, it, tight));
      ASSERT_TRUE(solve_manifold(s, x - e[k] * h, l, kEta, sol.g, b, it, tight));
      dp[k] = (a.at.p - b.at.p) * (0.5 / h);
    }
    double Gfd = std::fabs(dot(cross(dp[0], dp[1]), wl));
    if (!l.directional) Gfd /= dot(l.y - sol.at.p, l.y - sol.at.p);
    EXPECT_NEAR(G, Gfd, 1e-4 * Gfd) << i;
  }
  EXPECT_LE(worst, 8);
}

// (1c) Reflection (eta = 1, x above the water): on a wave of amplitude 0.02 (slopes to 0.13),
// x 0.2 above the point along the reflected ray of a sun up to 60 degrees from the zenith or
// a point light 3 units up (at most 0.4 away along it; a crest's mirror focuses 0.63 away: one
// solution), Newton from the mirror ray's seed
// converges to the known reflection point, and G equals the finite difference of re-solved
// chains (through flat water G = cos theta at x).
TEST(Manifold, NewtonConvergesOnAWavySurfaceToTheReflectionPoint) {
  const WavySurface s(0.02, 2 * kPiD);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(0, 1);
  int worst = 0;
  for (int i = 0; i < 40; ++i) {
    const double gx = 2 * U(rng), gy = 2 * U(rng);
    ManifoldPoint at;
    ASSERT_TRUE(s.eval(gx, gy, at));
    const Vec3d n = normalize(at.n);
    const ManifoldTarget l = random_light(rng, U, i % 2 == 0, 60.0, at.p);
    const Vec3d wl = l.directional ? l.w : normalize(l.y - at.p);
    const Vec3d up = n * (2 * dot(n, wl)) - wl;  // the mirrored direction
    const Vec3d x = at.p + up * (0.2 / up.z);
    // The seed: the mirror ray from x (the sun's direction mirrored, or the line to the point
    // light's image in z = 0) to z = 0.
    const Vec3d img = l.directional ? Vec3d{0, 0, 0} : Vec3d{l.y.x, l.y.y, -l.y.z};
    const Vec3d ws = l.directional ? Vec3d{wl.x, wl.y, -wl.z} : normalize(img - x);
    const Vec3d q = x + ws * (-x.z / ws.z);
    ManifoldSolution sol;
    int it = 0;
    ASSERT_TRUE(solve_manifold(s, x, l, 1.0, {q.x, q.y}, sol, it)) << i;
    EXPECT_TRUE(is_reflection(sol.at, x, l));
    EXPECT_FALSE(is_refraction(sol.at, x, l));
    EXPECT_NEAR(sol.g.x, gx, 1e-5) << i;
    EXPECT_NEAR(sol.g.y, gy, 1e-5) << i;
    worst = std::max(worst, it);
    const Vec3d e1{1, 0, 0}, e2{0, 1, 0};
    const double G = manifold_geometry(sol.at, x, e1, e2, l, 1.0);
    const double h = 1e-5;
    Vec3d dp[2];
    const Vec3d e[2] = {e1, e2};
    for (int k = 0; k < 2; ++k) {
      ManifoldSolution a, b;
      ManifoldSolverOptions tight;
      tight.tolerance = 1e-12;
      ASSERT_TRUE(solve_manifold(s, x + e[k] * h, l, 1.0, sol.g, a, it, tight));
      ASSERT_TRUE(solve_manifold(s, x - e[k] * h, l, 1.0, sol.g, b, it, tight));
      dp[k] = (a.at.p - b.at.p) * (0.5 / h);
    }
    double Gfd = std::fabs(dot(cross(dp[0], dp[1]), wl));
    if (!l.directional) Gfd /= dot(l.y - sol.at.p, l.y - sol.at.p);
    EXPECT_NEAR(G, Gfd, 1e-4 * Gfd) << i;
  }
  EXPECT_LE(worst, 10);
  // Flat water: a point 0.5 above it, a sun 65 degrees from the zenith: G = cos theta at x
  // for a surface element facing the reflected light's horizontal part (a wall).
  const PlaneManifold plane(0.0);
  const Vec3d x{2, 0, 0.5};
  ManifoldTarget l;
  const double t = 65 * kPiD / 180;
  l.w = {-std::sin(t), 0, std::cos(t)};
  ManifoldSolution sol;
  int it = 0;
  ASSERT_TRUE(solve_manifold(plane, x, l, 1.0, {1, 0}, sol, it));
  EXPECT_NEAR(sol.at.p.x, 2 - 0.5 * std::tan(t), 1e-9);
  EXPECT_NEAR(manifold_geometry(sol.at, x, {0, 1, 0}, {0, 0, 1}, l, 1.0), std::sin(t), 1e-9);
}

// (1b) The seed disc holds every solution: over waves that fold (amplitude 0.04, wavelength
// 0.5, slopes up to 0.5; x 1 below, past the focus) every solution that Newton finds from a
// dense lattice of seeds over 3 x 3 units lies within seed_disc_radius of the seed point, for
// suns up to 40 degrees from the zenith.
TEST(Manifold, EverySolutionLiesInTheSeedDisc) {
  const double A = 0.04, k = 2 * kPiD / 0.5;
  const WavySurface s(A, k);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  int several = 0;
  double worst = 0;
  for (int i = 0; i < 12; ++i) {
    const Vec3d x{U(rng), U(rng), -1.0};
    ManifoldTarget l;
    const double th = 40.0 * kPiD / 180 * U(rng), ph = 2 * kPiD * U(rng);
    l.w = {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    Vec3d ws{l.w.x / kEta, l.w.y / kEta, 0};
    ws.z = std::sqrt(1 - ws.x * ws.x - ws.y * ws.y);
    const Vec3d q = x + ws * (-x.z / ws.z);  // the seed ray at the mean level (within A)
    const double r = seed_disc_radius(A, -A, x.z, std::acos(ws.z), A * k);
    std::vector<ManifoldSolution> found;
    for (int a = 0; a <= 60; ++a)
      for (int b = 0; b <= 60; ++b) {
        ManifoldSolution sol;
        int it = 0;
        const GridCoords seed{q.x - 1.5 + 0.05 * a, q.y - 1.5 + 0.05 * b};
        if (!solve_manifold(s, x, l, kEta, seed, sol, it) || !is_refraction(sol.at, x, l)) continue;
        bool known = false;
        for (const auto& f : found)
          known = known || (std::fabs(f.g.x - sol.g.x) < 1e-4 && std::fabs(f.g.y - sol.g.y) < 1e-4);
        if (!known) found.push_back(sol);
      }
    ASSERT_FALSE(found.empty()) << i;
    several += found.size() > 1 ? 1 : 0;
    for (const auto& f : found) {
      const double d = std::hypot(f.g.x - q.x, f.g.y - q.y);
      worst = std::max(worst, d / r);
      EXPECT_LT(d, r) << i << ": a solution " << d << " from the seed point, radius " << r;
    }
  }
  EXPECT_GT(several, 0);  // the configuration folds
  RecordProperty("farthest_solution_over_radius", std::to_string(worst));
}

// (1c) The solver's surface is the one the rays hit: on a wavy patch moving at 2 units/s with
// motion blur, for rays at random times, GridManifold at the ray's time evaluated at the hit's
// grid coordinates gives Embree's hit point and its shading normal.
TEST(Manifold, GridSurfaceIsWhatTheRaysHitAtTheirTime) {
  test_support::TempDir tmp("manifold");
  test::PatchSpec p;
  p.width = 17, p.height = 13;
  p.height_fn = [](int x, int y, int t) { return 0.05f * std::sin(0.9f * x - 0.5f * y + t); };
  p.u_fn = [](int, int, int) { return 2.f; };
  const Scene scene = test::make_test_scene(tmp, p, {{"environment", {{"ground", false}}}}, 2.0);
  RenderSettings rs;
  rs.shutter = 0.5;
  EmbreeDevice device;
  World w(device, scene, rs, 0.0);
  SurfaceAuthor sa(scene);
  sa.load(2);
  sa.build();
  w.update({{&sa.mesh(), nullptr, false}}, {}, {});
  ASSERT_EQ(w.grid_surfaces(), 1);
  const WaterGeometry& g = w.water_geometry(0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> U(0, 1);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    Ray r;
    r.o = {1.6f * U(rng) - 0.8f, 1.6f * U(rng) - 0.8f, 1.f};
    r.d = normalize(Vec3f{0.3f * U(rng) - 0.15f, 0.3f * U(rng) - 0.15f, -1.f});
    r.time = U(rng);
    const SurfaceHit h = w.intersect(r);
    if (!h.valid || h.kind != SurfaceKind::Water) continue;
    ++hits;
    const GridManifold m(g, r.time);
    const GridCoords c = m.coords(h.prim_id, h.bary.x, h.bary.y);
    ManifoldPoint at;
    ASSERT_TRUE(m.eval(c.x, c.y, at));
    EXPECT_LT(length(Vec3f(at.p) - h.sp.p), 2e-5f) << i;
    EXPECT_GT(dot(Vec3f(normalize(at.n)), h.sp.n), 1.f - 1e-5f) << i;
  }
  EXPECT_GT(hits, 150);
}

// (2) Flat water, depth 1 over a white bed, absorbing (0.4, 0.1, 0) per unit, a delta sun of
// irradiance 3 and one of 0.53 degrees (its cone's mean cosine differs from 1 by 1e-5), the
// camera straight down: L = (1 - F0) exp(-sigma d) a E_b / (pi n^2) with
// E_b = E cos(theta) (1 - F(theta)) exp(-sigma d / cos theta_w).
TEST(Manifold, FlatWaterGivesTheClosedFormIrradianceWithOneSolution) {
  const double d = 1.0, E = 3.0;
  const double sigma[3] = {0.4, 0.1, 0.0};
  for (double angle : {0.0, 0.53})
    for (double theta : {0.0, 30.0, 60.0}) {
      if (angle > 0 && theta == 0) continue;  // the camera would see the sun's glint
      Scene sc = water_scene(400.0, 0, 1, 16, d);
      sc.environment.water_absorption = {sigma[0], sigma[1], sigma[2]};
      sc.lights = {sun(theta, E, angle)};
      test::look(sc, {0, 0, 5}, {0, 0, 0}, 1, {0, 1, 0});
      FrameRenderer fr(sc, test::tiny(4, 4, 64, Caustics::Manifold, 2));
      Film film;
      fr.render(1, film);
      Rgb m{};
      for (const Rgb& p : film.beauty) m += p / float(film.beauty.size());
      const double th = theta * kPiD / 180;
      const double F0 = test::fresnel_reference(0, kEta), F = test::fresnel_reference(th, kEta);
      const double cos_w = std::cos(std::asin(std::sin(th) / kEta));
      const float got[3] = {m.x, m.y, m.z};
      for (int c = 0; c < 3; ++c) {
        const double Eb = E * std::cos(th) * (1 - F) * std::exp(-sigma[c] * d / cos_w);
        const double L = (1 - F0) * std::exp(-sigma[c] * d) * Eb / (kPiD * kEta * kEta);
        EXPECT_NEAR(got[c], L, 0.005 * L)
            << theta << " degrees, sun " << angle << ", channel " << c;
      }
      const ManifoldStats st = manifold_stats(fr.direct_light());
      EXPECT_GT(st.connections, 0u);
      EXPECT_EQ(st.solutions, st.connections) << theta;  // exactly one solution each
      EXPECT_EQ(st.capped, 0u);
    }
}

// (2b) A point light of intensity I at height h above flat water, the bed d below, seen straight
// down at the point under the light: a ray leaving the light at a small angle phi meets the
// surface at h phi from the axis and the bed at (h + d / n) phi (refracted to phi / n), so
// E = I T(0) exp(-sigma d) / (h + d / n)^2, and the camera gets (1 - F0) exp(-sigma d) a E /
// (pi n^2); 0.5% (a 0.2 degree view: the irradiance varies by 1e-5 across it).
TEST(Manifold, PointLightThroughFlatWaterGivesTheClosedForm) {
  const double d = 0.8, h = 2.0, I = 5.0;
  const double sigma[3] = {0.4, 0.1, 0.0};
  Scene sc = water_scene(400.0, 0, 1, 16, d);
  sc.environment.water_absorption = {sigma[0], sigma[1], sigma[2]};
  LightSettings pt;
  pt.type = "point";
  pt.position = {0, 0, h};
  pt.intensity = I;
  sc.lights = {pt};
  test::look(sc, {0, 0, 5}, {0, 0, 0}, 0.2, {0, 1, 0});
  FrameRenderer fr(sc, test::tiny(4, 4, 16, Caustics::Manifold, 2));
  Film film;
  fr.render(1, film);
  Rgb m{};
  for (const Rgb& p : film.beauty) m += p / float(film.beauty.size());
  const double F0 = test::fresnel_reference(0, kEta);
  const float got[3] = {m.x, m.y, m.z};
  for (int c = 0; c < 3; ++c) {
    const double E = I * (1 - F0) * std::exp(-sigma[c] * d) / std::pow(h + d / kEta, 2);
    const double L = (1 - F0) * std::exp(-sigma[c] * d) * E / (kPiD * kEta * kEta);
    EXPECT_NEAR(got[c], L, 0.005 * L) << "channel " << c;
  }
}

// (3) Wavy water (amplitude 0.04, wavelength 1: slopes up to 0.25) 0.3 above a grey bed
// (albedo 0.5, so that the interreflections under the surface, which "path" reaches one vertex
// later than the NEE modes, fade within max_depth 12), absorbing, a sun of 10 degrees 20 degrees
// from the zenith, no sky; the camera looks down at the bed through the water (16 x 16 pixels).
// "path" finds the sun through the surface by BSDF sampling (a 10 degree sun: converging),
// "manifold" by its connections. The means at 4096 spp (Sobol: path's own spread between
// seeds is under 1% there); the RMSE between the two at equal spp (independent samples, 32 x
// 32 pixels) at 16, 64 and 256 spp must halve with each fourfold (the sum of both variances over
// spp; a bias between them would hold it up).
Scene sunlit_waves(double wavelength = 1.0, double depth = 0.3) {
  Scene sc = water_scene(4.0, 0.04, wavelength, 81, depth);
  sc.environment.water_absorption = {0.3, 0.1, 0.05};
  sc.environment.ground_color = {0.5, 0.5, 0.5};
  sc.lights = {sun(20, 3, 10)};
  test::look(sc, {0.3, -0.2, 2.5}, {0.3, -0.2, -0.3}, 30, {0, 1, 0});
  return sc;
}

TEST(Manifold, AgreesWithPathTracingOnTheBedMean) {
  const Scene sc = sunlit_waves();
  const double m = mean_luminance(frame(sc, Caustics::Manifold, 4096, 5, true));
  const double p = mean_luminance(frame(sc, Caustics::Path, 4096, 6, true));
  EXPECT_NEAR(m, p, 0.02 * p);
  RecordProperty("bed_mean_manifold", std::to_string(m));
  RecordProperty("bed_mean_path", std::to_string(p));
}

// (4) The same over shorter waves (wavelength 0.5, slopes up to 0.5: the crests focus about
// 0.6 below the surface) and a bed 1 unit deep: past the focus the caustic folds, several
// refraction points light one bed point, and the random part's Bernoulli-weighted solutions
// carry their share (the deterministic seed's Newton alone finds 0.8 a connection). Measured
// (docs/rendering.md "Caustics"): manifold 4.5% under path here; with max_depth 3 (one
// refraction in both, no interreflection) -3.8%, -3.2% and +0.1% over three seed pairs, each
// estimator spreading by about 2% at 4096 spp: a deficit of up to about 2% where the caustic
// folds is not excluded, so the bound is 5%.
TEST(Manifold, AgreesWithPathTracingWhereTheCausticFolds) {
  const Scene sc = sunlit_waves(0.5, 1.0);
  RenderSettings rs = test::tiny(16, 16, 4096, Caustics::Manifold, 12, 5);
  rs.sampler = SamplerChoice::Sobol;
  FrameRenderer fr(sc, rs);
  Film film;
  fr.render(1, film);
  const double m = mean_luminance(film.beauty);
  const double p = mean_luminance(frame(sc, Caustics::Path, 4096, 6, true));
  EXPECT_NEAR(m, p, 0.05 * p);
  const ManifoldStats st = manifold_stats(fr.direct_light());
  EXPECT_GT(st.trials, st.connections / 10);  // other solutions were found and weighted
  EXPECT_EQ(st.capped, 0u);
  RecordProperty("bed_mean_manifold", std::to_string(m));
  RecordProperty("bed_mean_path", std::to_string(p));
  RecordProperty("trials_per_connection",
                 std::to_string(double(st.trials) / double(st.connections)));
}

// (5) A curved grid like the demo's (scenes/demo.json: a strip on a Catmull-Rom S-curve, here
// its path scaled by 0.6, 0.96 wide over a 141 x 31 patch): waves of amplitude 0.03 and
// wavelength 0.8 along and across the strip (slopes up to 0.24, focusing 2 units down: no
// folds at the bed 0.3 below), a sun 50 degrees from the zenith (the seed ray 35 degrees from
// the vertical, crossing 6 cells) of 20 degrees (so that "path" converges: its bed mean spreads
// by 0.7% over four seeds at 4096 spp; with a 10 degree sun by 3%), the camera looking down at
// the first bend, where the grid's cells are sheared and 0.7-1.3 times as long on its inside
// and outside; every pixel's bed point lies under the strip (beyond its footprint the bed is
// dry: a shadow ray from there passes under the strip's surface, as no bank closes the water).
// Manifold and path agree on the bed's mean within 2% (measured: 0.1752 against 0.1767,
// 0.1771, 0.1748, 0.1757 for four path seeds; "off", without the caustic pattern, 0.1843).
Scene sunlit_curved_strip() {
  constexpr int nx = 141, ny = 31;
  const double length = 5.0, width = 0.96, lambda = 0.8;
  const double a = 0.03;
  Scene sc = water_scene(4.0, 0, 1, 8, 0.3);
  PatchFrame f(nx, ny);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const double s = length * x / (nx - 1), t = width * y / (ny - 1);
      f.height(x, y) = float(a * std::sin(2 * kPiD * s / lambda) * std::cos(2 * kPiD * t / lambda));
    }
  std::vector<PatchFrame> frames;
  frames.push_back(std::move(f));
  sc.surface.source = std::make_shared<MemoryPatchSource>(std::move(frames), 25.0);
  BaseSpec& b = sc.surface.base;
  b.kind = BaseKind::Strip;
  b.curve = CurveKind::CatmullRom;
  b.width = width;
  b.path = {{-2.4, 0, 0}, {-0.9, 0.42, 0}, {0.9, -0.42, 0}, {2.4, 0, 0}};
  sc.environment.water_absorption = {0.3, 0.1, 0.05};
  sc.environment.ground_color = {0.5, 0.5, 0.5};
  sc.lights = {sun(50, 3, 20)};
  sc.lights[0].direction = {-0.5417, -0.5417, -0.6428};  // 50 degrees, from the (+x, +y) side
  test::look(sc, {-0.85, 0.42, 2.2}, {-0.85, 0.42, -0.3}, 14, {0, 1, 0});
  return sc;
}

TEST(Manifold, AgreesWithPathTracingOnACurvedGrid) {
  const Scene sc = sunlit_curved_strip();
  RenderSettings rs = test::tiny(16, 16, 4096, Caustics::Manifold, 12, 5);
  rs.sampler = SamplerChoice::Sobol;
  FrameRenderer fr(sc, rs);
  Film film;
  fr.render(1, film);
  const double m = mean_luminance(film.beauty);
  const double p = mean_luminance(frame(sc, Caustics::Path, 4096, 6, true));
  const double o = mean_luminance(frame(sc, Caustics::Off, 256, 7, true));
  EXPECT_NEAR(m, p, 0.02 * p);
  const ManifoldStats st = manifold_stats(fr.direct_light());
  EXPECT_GT(st.connections, 0u);
  EXPECT_EQ(st.capped, 0u);
  RecordProperty("bed_mean_manifold", std::to_string(m));
  RecordProperty("bed_mean_path", std::to_string(p));
  RecordProperty("bed_mean_off", std::to_string(o));
  RecordProperty("converged", std::to_string(double(st.converged) / double(st.solves)));
  RecordProperty("solutions_per_connection",
                 std::to_string(double(st.solutions) / double(st.connections)));
}

TEST(Manifold, RmseAgainstPathTracingFallsAsOneOverSqrtSpp) {
  const Scene sc = sunlit_waves();
  const int spp[3] = {16, 64, 256};
  double rmse[3];
  for (int k = 0; k < 3; ++k) {
    const auto m = frame(sc, Caustics::Manifold, spp[k], 11 + k, false, 32);
    const auto p = frame(sc, Caustics::Path, spp[k], 21 + k, false, 32);
    double se = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const double d = luminance(m[i]) - luminance(p[i]);
      se += d * d;
    }
    rmse[k] = std::sqrt(se / double(m.size()));
    RecordProperty("rmse_" + std::to_string(spp[k]), std::to_string(rmse[k]));
  }
  for (int k = 0; k < 2; ++k) {
    const double ratio = rmse[k] / rmse[k + 1];
    EXPECT_GT(ratio, 1.6) << spp[k] << " -> " << spp[k + 1] << " spp: " << rmse[k] << " -> "
                          << rmse[k + 1];
    EXPECT_LT(ratio, 2.5) << spp[k] << " -> " << spp[k + 1] << " spp";
  }
}

}  // namespace
}  // namespace wc
