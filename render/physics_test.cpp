// The renderer against analytic answers (issue 10, "What it must show"): scenes built in code
// as wc::Scene objects with an in-memory water surface (MemoryPatchSource), rendered by
// FrameRenderer (authoring, geometry, camera, integrator, lights and materials together) into
// an in-memory film. Tiny images and many samples per pixel, box filter, no motion blur.
//   (1) white furnace: non-absorbing wavy water, no ground, uniform white environment: 1
//   (2) fully absorbing water under a uniform white sky: the Fresnel reflectance at 0, 30, 60
//       and 80 degrees incidence
//   (3) a Lambertian plane under a sun of irradiance E: albedo E cos(theta) / pi
//   (4) Beer–Lambert through a flat layer over a white bed, overhead sun and camera
//   (5) HDRI importance sampling through the renderer against uniform sampling
//   (6) a sun at an angle through a flat surface: Fresnel transmittance from the air side at
//       the sun's angle and Beer–Lambert along the refracted path (caustics "off")
//   (7) a flat pool of clear water seen straight down, a sun 30 degrees from the zenith: the
//       bed as bright at the footprint's edges as at its centre (the water's edge model)
//   (8) Russian roulette under water: paths not cut for the 1/n^2 of refraction
//   (9) render.clamp on the plane of (3): a sample's contribution scaled to the limit
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "author/scene.h"
#include "core/patch_source.h"
#include "render/bsdf.h"
#include "render/lights.h"
#include "render/render.h"
#include "render/render_test_util.h"
#include "render/sampler.h"
#include "render/texture.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

constexpr double kPiD = std::numbers::pi;
constexpr double kIor = 1.333;

double deg(double d) {
  return d * kPiD / 180.0;
}

// A square water surface of side `size` centred on the origin, heights amplitude * sin * cos
// (wavelength `wavelength`) on an n x n patch; no lights, a black sky, no ground, water that
// neither absorbs nor tints.
Scene water_scene(double size, double amplitude = 0, double wavelength = 1, int n = 16) {
  return test::wavy_water_scene("physics", size, amplitude, wavelength, n, kIor);
}

Film render(const Scene& sc, const RenderSettings& rs) {
  FrameRenderer fr(sc, rs);
  Film film;
  fr.render(1, film);
  return film;
}

Rgb mean_beauty(const Film& f) {
  Rgb s{};
  for (const Rgb& p : f.beauty) s += p;
  return s / float(f.beauty.size());
}

// (1) Every path through non-absorbing water under a uniform environment carries exactly the
// environment's radiance: reflection and refraction split by Fresnel (R + T = 1), the radiance
// scaling 1/n^2 into the water undone by n^2 out of it (or by the environment seen from inside
// the half-space, whose radiance there is n^2 times: the equilibrium). Wavy water, seen at
// 50 degrees, makes paths reflect, refract, cross back and totally reflect inside.
TEST(Physics, WhiteFurnace) {
  Scene sc = water_scene(4.0, 0.12, 1.0, 24);
  sc.environment.sky_zenith = sc.environment.sky_horizon = {1, 1, 1};
  sc.surface.subdivision = 1;
  test::look(sc, {0, -4, 3.5}, {0, 0, 0}, 20);
  const Film f = render(sc, test::tiny(6, 4, 256));
  for (std::size_t k = 0; k < f.beauty.size(); ++k) {
    EXPECT_NEAR(f.beauty[k].x, 1.f, 0.01f) << "pixel " << k;
    EXPECT_NEAR(f.beauty[k].y, 1.f, 0.01f) << "pixel " << k;
    EXPECT_NEAR(f.beauty[k].z, 1.f, 0.01f) << "pixel " << k;
  }
}

// (2) Water that absorbs everything entering it, under a uniform white sky of radiance 1:
// the only light the camera gets is the sky reflected by the surface, F(theta) * 1. (Written
// when each camera sample reflected with probability F (value 1) or refracted and was absorbed
// (0): sqrt((1 - F) / (F N)) under 0.62% for each angle, N = 16 pixels x spp, the tolerance
// of 2% (the issue's) over 3 sigma; now both lobes are followed, (2b).)
TEST(Physics, FresnelReflectanceOfAbsorbingWater) {
  struct Case {
    double angle;
    int spp;
  };
  for (const Case c : {Case{0, 72000}, Case{30, 72000}, Case{60, 24000}, Case{80, 3000}}) {
    Scene sc = water_scene(400.0);
    sc.environment.sky_zenith = sc.environment.sky_horizon = {1, 1, 1};
    sc.environment.water_absorption = {1e3, 1e3, 1e3};
    const double a = deg(c.angle);
    // fov 0.2 degrees: every ray within 0.1 degrees of the nominal incidence.
    if (c.angle == 0)
      test::look(sc, {0, 0, 5}, {0, 0, 0}, 0.2, {0, 1, 0});
    else
      test::look(sc, {0, -5 * std::sin(a), 5 * std::cos(a)}, {0, 0, 0}, 0.2);
    const Film f = render(sc, test::tiny(4, 4, c.spp));
    const double F = test::fresnel_reference(a, kIor);
    const Rgb m = mean_beauty(f);
    EXPECT_NEAR(m.x, F, 0.02 * F) << c.angle << " degrees";
    EXPECT_NEAR(m.y, F, 0.02 * F) << c.angle << " degrees";
    if (c.angle == 0) {
      EXPECT_NEAR(m.z, 0.0204, 0.02 * 0.0204);  // the number
    }
  }
}

// (2b) The same at 4 samples a pixel: the camera's hit on the water follows both lobes, each
// weighted by its Fresnel probability (render/integrator.cpp continue_path), so every sample
// is F(theta) itself; one lobe chosen with probability F would leave a pixel of 4 samples
// anywhere in {0, 1/4, ..., 1} (relative standard deviation sqrt((1 - F) / (4 F)) >= 0.9).
TEST(Physics, CameraHitOnTheWaterFollowsBothLobes) {
  for (const double angle : {0.0, 30.0, 60.0, 80.0}) {
    Scene sc = water_scene(400.0);
    sc.environment.sky_zenith = sc.environment.sky_horizon = {1, 1, 1};
    sc.environment.water_absorption = {1e3, 1e3, 1e3};
    const double a = deg(angle);
    if (angle == 0)
      test::look(sc, {0, 0, 5}, {0, 0, 0}, 0.2, {0, 1, 0});
    else
      test::look(sc, {0, -5 * std::sin(a), 5 * std::cos(a)}, {0, 0, 0}, 0.2);
    const Film f = render(sc, test::tiny(4, 4, 4));
    const double F = test::fresnel_reference(a, kIor);
    // 2% (test (2)'s tolerance; F varies over the 0.2 degree field at 60 and 80 degrees).
    for (const Rgb& p : f.beauty) EXPECT_NEAR(p.x, F, 0.02 * F) << angle << " degrees";
  }
}

// (3) The bed alone (the water surface far away and tiny), albedo a, under a sun of
// irradiance E at zenith angle theta and a black sky: L = a E cos(theta) / pi.
TEST(Physics, LambertianPlaneUnderTheSun) {
  for (double theta : {0.0, 30.0, 60.0}) {
    Scene sc = water_scene(0.01);
    sc.surface.shape.placement.position = {3000, 0, 1};  // the bed lies at z = 1 - 1 = 0
    sc.environment.ground = true;
    sc.environment.ground_depth = 1;
    sc.environment.ground_color = {0.6, 0.4, 0.2};
    LightSettings sun;
    sun.type = "sun";
    sun.direction = {std::sin(deg(theta)), 0, -std::cos(deg(theta))};
    sun.intensity = 2.5;
    sun.color = {1, 1, 1};
    sun.angle_deg = 0.5;
    sc.lights = {sun};
    test::look(sc, {0, -1, 2}, {0, 0, 0}, 10);
    const Film f = render(sc, test::tiny(4, 4, 16));
    for (const Rgb& p : f.beauty) {
      const double e = 2.5 * std::cos(deg(theta)) / kPiD;
      EXPECT_NEAR(p.x, 0.6 * e, 0.01 * 0.6 * e) << theta;
      EXPECT_NEAR(p.y, 0.4 * e, 0.01 * 0.4 * e) << theta;
      EXPECT_NEAR(p.z, 0.2 * e, 0.01 * 0.2 * e) << theta;
    }
  }
}

// (4) Beer–Lambert. A flat water layer of depth d over a white Lambertian bed (albedo a = 1),
// absorption sigma per channel, no tint; an overhead sun of irradiance E (a delta light, so
// the beam stays vertical), a black sky, the camera straight down.
//   The sun crosses the surface at normal incidence: a fraction 1 - F0 enters
//   (F0 = ((n - 1) / (n + 1))^2), and exp(-sigma d) of it reaches the bed, whose irradiance
//   is E_b = E (1 - F0) exp(-sigma d). The bed's radiance (in the water) is a E_b / pi.
//   Going up it is attenuated by exp(-sigma d) again and crosses the surface with
//   transmittance 1 - F0; the radiance in the air is 1 / n^2 of the radiance in the water
//   times that transmittance (radiance / n^2 is invariant: the n-squared law).
//     single scattering:  L1 = a E (1 - F0)^2 exp(-2 sigma d) / (pi n^2)
//   Light the bed sends up at angle theta is partly reflected back by the surface (Fresnel
//   from inside, total past the critical angle) through a path of 2 d / cos(theta): the bed
//   gets back a fraction a rho of its irradiance each round trip,
//     rho = 2 int_0^{pi/2} R_in(theta) exp(-2 sigma d / cos theta) cos theta sin theta dtheta,
//   so its irradiance is E_b / (1 - a rho) (an infinite flat layer: every point alike), and
//     all orders:         L = L1 / (1 - a rho).
// max_depth 2 stops the path at the second surface hit (single scattering); max_depth 32 lets
// the series converge.
double rho_internal(double sigma_d) {
  const int n = 20000;
  double s = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * (kPiD / 2) / n, c = std::cos(t);
    s += fresnel_dielectric(float(c), float(1 / kIor)) * std::exp(-2 * sigma_d / c) * c *
         std::sin(t);
  }
  return 2 * s * (kPiD / 2) / n;
}

TEST(Physics, BeerLambertThroughAFlatLayer) {
  const double d = 1.0, E = 3.0;
  const Vec3d sigma{0.1, 0.4, 1.2};
  Scene sc = water_scene(400.0);
  sc.environment.ground = true;
  sc.environment.ground_depth = d;
  sc.environment.ground_color = {1, 1, 1};
  sc.environment.water_absorption = sigma;
  LightSettings sun;
  sun.direction = {0, 0, -1};
  sun.intensity = E;
  sun.angle_deg = 0;
  sc.lights = {sun};
  test::look(sc, {0, 0, 5}, {0, 0, 0}, 1, {0, 1, 0});
  const double F0 = std::pow((kIor - 1) / (kIor + 1), 2);
  const double s[3] = {sigma.x, sigma.y, sigma.z};
  // max_depth 32 twice: Russian roulette from the third vertex (the default) and from the
  // first (every vertex under water tested, the throughput there 1/n^2 of its roulette value):
  // both unbiased.
  for (auto [max_depth, rr_depth] : {std::pair{2, 3}, std::pair{32, 3}, std::pair{32, 1}}) {
    RenderSettings rs = test::tiny(4, 4, 1024, Caustics::Off, max_depth);
    rs.rr_depth = rr_depth;
    const Film f = render(sc, rs);
    const Rgb m = mean_beauty(f);
    const float got[3] = {m.x, m.y, m.z};
    for (int c = 0; c < 3; ++c) {
      const double L1 = E * std::pow(1 - F0, 2) * std::exp(-2 * s[c] * d) / (kPiD * kIor * kIor);
      const double L = max_depth == 2 ? L1 : L1 / (1 - rho_internal(s[c] * d));
      EXPECT_NEAR(got[c], L, 0.02 * L) << "channel " << c << ", max_depth " << max_depth
                                       << ", rr_depth " << rr_depth << ", single scattering " << L1;
    }
  }
}

// (6) A flat water layer of depth d over a white Lambertian bed (a = 1), a delta sun of
// irradiance E at zenith angle theta, a black sky, the camera straight down, single
// scattering (max_depth 2). Through a flat interface the flux per horizontal area is
// conserved: the bed receives E_b = E cos(theta) (1 - F(theta)) exp(-sigma d / cos(theta_w)),
// F the Fresnel reflectance of light arriving from the air at theta (equal, by reciprocity,
// to the one from the water side at the refracted angle theta_w, sin(theta_w) = sin(theta) /
// n), the absorption along the refracted path. The camera sees it through the surface at
// normal incidence: L = (1 - F0) exp(-sigma d) a E_b / (pi n^2). 60 and 75 degrees lie past
// the critical angle of the water side (48.6 degrees): a water-side F at the sun's own angle
// would give 0 there; the unbent path length d / cos(theta) would give exp(-0.8) for 0.45 at
// 60 degrees in the red channel instead of exp(-0.526) (0.59).
TEST(Physics, SunThroughAFlatSurfaceAtAnAngle) {
  const double d = 1.0, E = 3.0;
  const Vec3d sigma{0.4, 0.1, 0.0};
  for (double theta : {0.0, 30.0, 60.0, 75.0}) {
    Scene sc = water_scene(400.0);
    sc.environment.ground = true;
    sc.environment.ground_depth = d;
    sc.environment.ground_color = {1, 1, 1};
    sc.environment.water_absorption = sigma;
    LightSettings sun;
    sun.direction = {std::sin(deg(theta)), 0, -std::cos(deg(theta))};
    sun.intensity = E;
    sun.angle_deg = 0;
    sc.lights = {sun};
    test::look(sc, {0, 0, 5}, {0, 0, 0}, 1, {0, 1, 0});
    const Film f = render(sc, test::tiny(4, 4, 256, Caustics::Off, 2));
    const Rgb m = mean_beauty(f);
    const double F0 = test::fresnel_reference(0, kIor),
                 F = test::fresnel_reference(deg(theta), kIor);
    const double cos_w = std::cos(std::asin(std::sin(deg(theta)) / kIor));
    const double s[3] = {sigma.x, sigma.y, sigma.z};
    const float got[3] = {m.x, m.y, m.z};
    for (int c = 0; c < 3; ++c) {
      const double Eb = E * std::cos(deg(theta)) * (1 - F) * std::exp(-s[c] * d / cos_w);
      const double L = (1 - F0) * std::exp(-s[c] * d) * Eb / (kPiD * kIor * kIor);
      EXPECT_NEAR(got[c], L, 0.01 * L) << theta << " degrees, channel " << c;
    }
  }
}

// (7) The water's edge (docs/rendering.md "The water's edge"). A flat pool 4 x 4 units of clear
// water, depth 1 over a white bed, a delta sun 30 degrees from the zenith, a black sky, the
// camera straight down (nearly orthographic, framing 98% of the pool). The body continues at
// its rest level beyond the footprint, so a flat pool is an infinite flat layer to every path
// in it: the sun ray of a bed point near the sun-side edge, which leaves the footprint
// sideways before it reaches the surface (0.58 units of the edge at depth 1), refracts out
// through that flat continuation exactly as through the surface; paths that bounce off the
// bed and leave sideways do the same. Every edge strip (the outermost pixel column or row)
// must be within 5% of the centre's 4 x 4 pixels, in each channel. With the water ending at
// the footprint's edge for such paths (no continuation), the sun-side strip got no sun: 0.1%
// of the centre (docs/rendering.md).
TEST(Physics, PoolBedAsBrightAtTheFootprintEdgeAsAtTheCentre) {
  const double side = 4.0, d = 1.0, E = 3.0, theta = 30.0, height = 40.0;
  Scene sc = water_scene(side);
  sc.environment.ground = true;
  sc.environment.ground_depth = d;
  sc.environment.ground_color = {1, 1, 1};
  sc.environment.water_absorption = {0.05, 0.1, 0.3};
  LightSettings sun;
  sun.direction = {std::sin(deg(theta)), 0, -std::cos(deg(theta))};  // from -x
  sun.intensity = E;
  sun.angle_deg = 0;
  sc.lights = {sun};
  const double fov = 2 * std::atan(0.98 * side / 2 / height) * 180 / kPiD;
  test::look(sc, {0, 0, height}, {0, 0, 0}, fov, {0, 1, 0});
  const int n = 16;
  const Film f = render(sc, test::tiny(n, n, 256, Caustics::Off, 32));
  auto mean = [&](int x0, int x1, int y0, int y1) {
    Rgb s{};
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) s += f.beauty[f.index(x, y)];
    return s / float((x1 - x0) * (y1 - y0));
  };
  const Rgb centre = mean(n / 2 - 2, n / 2 + 2, n / 2 - 2, n / 2 + 2);
  // The centre against the infinite flat layer of test 4, all orders: the sun's single
  // scattering L1 (test 6's figure) over 1 - rho, rho the fraction of its light the bed gets
  // back from the surface (total internal reflection past 48.6 degrees included, which the
  // continuation sends back where the footprint ends: without it the centre was 0.424 in red
  // against this 0.62).
  const double F0 = test::fresnel_reference(0, kIor), F = test::fresnel_reference(deg(theta), kIor);
  const double cos_w = std::cos(std::asin(std::sin(deg(theta)) / kIor));
  const double sigma[3] = {0.05, 0.1, 0.3};
  const float got[3] = {centre.x, centre.y, centre.z};
  for (int c = 0; c < 3; ++c) {
    const double L1 = (1 - F0) * std::exp(-sigma[c] * d) * E * std::cos(deg(theta)) * (1 - F) *
                      std::exp(-sigma[c] * d / cos_w) / (kPiD * kIor * kIor);
    const double L = L1 / (1 - rho_internal(sigma[c] * d));
    EXPECT_NEAR(got[c], L, 0.03 * L) << "centre, channel " << c;
  }
  const struct {
    const char* name;
    int x0, x1, y0, y1;
  } strips[] = {{"sun side (x = -2)", 0, 1, 0, n},
                {"far side (x = +2)", n - 1, n, 0, n},
                {"y = +2", 0, n, 0, 1},
                {"y = -2", 0, n, n - 1, n}};
  for (const auto& s : strips) {
    const Rgb e = mean(s.x0, s.x1, s.y0, s.y1);
    std::printf("%s: %.3f %.3f %.3f of the centre\n", s.name, e.x / centre.x, e.y / centre.y,
                e.z / centre.z);
    EXPECT_NEAR(e.x / centre.x, 1.0, 0.05) << s.name << ": red " << e.x << ", centre " << centre.x;
    EXPECT_NEAR(e.y / centre.y, 1.0, 0.05)
        << s.name << ": green " << e.y << ", centre " << centre.y;
    EXPECT_NEAR(e.z / centre.z, 1.0, 0.05) << s.name << ": blue " << e.z << ", centre " << centre.z;
  }
}

// (5) The bed (albedo a, the water far away) under an HDRI: a dark map (0.05) with one small
// bright patch (2x2 texels of 2000). Each pixel is a E / pi with E the irradiance from the
// map; the renderer's estimator (the HDRI's importance sampling, MIS-combined with the
// Lambertian's cosine sampling) must agree with uniform sampling of the sphere at a high
// sample count and have at least 10x lower variance than uniform sampling at equal count.
TEST(Physics, HdriImportanceSampling) {
  test_support::TempDir dir("wc_physics_hdri");
  const int W = 64, H = 32;
  std::vector<float> px(std::size_t(W) * H * 3, 0.05f);
  for (int y = 8; y < 10; ++y)
    for (int x = 20; x < 22; ++x)
      for (int c = 0; c < 3; ++c) px[(std::size_t(y) * W + x) * 3 + c] = 2000.f;
  const auto file = dir.path / "patch.exr";
  {
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(W, H, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
  }
  const double a = 0.5;
  Scene sc = water_scene(0.01);
  sc.surface.shape.placement.position = {3000, 0, 1};
  sc.environment.ground = true;
  sc.environment.ground_depth = 1;
  sc.environment.ground_color = {a, a, a};
  sc.environment.hdri = file;
  test::look(sc, {0, -1, 2}, {0, 0, 0}, 10);
  // 256 spp: the renderer's standard error under 0.3% of the mean (the 1% check below is over
  // 3 sigma; at 16 spp it was 1.1%, one sigma). Means of seeds 1-8 at 256 spp: 5.985-5.999
  // with the Sobol sampler (per-pixel variance 0.0093-0.0119), 5.980-6.026 with the
  // independent one (0.063-0.072), reference 5.9945.
  const int spp = 256;
  const Film f = render(sc, test::tiny(16, 16, spp, Caustics::Off, 2));

  // The reference and the uniform estimator's variance, by numerical integration over the
  // sphere of the map's radiance (as the renderer looks it up).
  const auto env = make_hdri(std::make_shared<Texture>(file), 1.f, 0.f);
  double m1 = 0, m2 = 0;  // E[X], E[X^2] of X = (a / pi) L cos+ 4 pi, w uniform on the sphere
  const int nt = 512, np = 1024;
  for (int i = 0; i < nt; ++i) {
    const double z = (i + 0.5) / nt;  // the upper hemisphere (X = 0 below)
    const double r = std::sqrt(1 - z * z);
    for (int j = 0; j < np; ++j) {
      const double phi = 2 * kPiD * (j + 0.5) / np;
      const Vec3f w{float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
      const double x = a / kPiD * env->eval_escaped(w).x * z * 4 * kPiD;
      const double dw = (1.0 / nt) * (2 * kPiD / np) / (4 * kPiD);  // probability of the cell
      m1 += x * dw;
      m2 += x * x * dw;
    }
  }
  const double var_uniform = m2 - m1 * m1;
  // Uniform sampling at a high sample count, in the test.
  Sampler s(99, 0, 0, 0);
  double mu = 0;
  const int nu = 1000000;
  for (int i = 0; i < nu; ++i) {
    const Vec2f u = s.get2d();
    const float z = 1.f - 2.f * u.x, r = std::sqrt(std::max(0.f, 1.f - z * z));
    const Vec3f w{r * std::cos(2 * kPi * u.y), r * std::sin(2 * kPi * u.y), z};
    mu += a / kPiD * env->eval_escaped(w).x * std::max(0.f, z) * 4 * kPiD;
  }
  mu /= nu;
  double mean = 0, var = 0;
  for (const Rgb& p : f.beauty) mean += p.x;
  mean /= double(f.beauty.size());
  for (const Rgb& p : f.beauty) var += (p.x - mean) * (p.x - mean);
  var /= double(f.beauty.size() - 1);
  const double var_render = var * spp;  // per camera sample (a pixel is the mean of spp)
  const double se_uniform = std::sqrt(var_uniform / nu);
  const double se_render = std::sqrt(var / double(f.beauty.size()));
  EXPECT_NEAR(mu, m1, 4 * se_uniform);
  EXPECT_NEAR(mean, mu, 4 * std::sqrt(se_uniform * se_uniform + se_render * se_render))
      << "renderer " << mean << ", uniform " << mu << ", reference " << m1;
  EXPECT_NEAR(mean, m1, 0.01 * m1);
  std::printf(
      "HDRI through the renderer: mean %.5f (reference %.5f, uniform %.5f); variance "
      "per sample %.4g, uniform %.4g: %.1fx lower\n",
      mean, m1, mu, var_render, var_uniform, var_uniform / var_render);
  EXPECT_GE(var_uniform / var_render, 10.0)
      << "variance per sample: uniform " << var_uniform << ", renderer " << var_render;
}

// (7) A white bed (a = 1) under clear water (no absorption), an overhead sun, the camera
// straight down, against the same scene with ior 1 (the water optically absent: no Fresnel,
// no bending, no radiance scaling). Every vertex of either carries a roulette throughput of 1
// (under water beta is 1/n^2, eta_scale n^2), so with roulette from the first vertex the
// share of rays kept (rays with roulette / rays without) must be the same in both: 0.05 cut
// per test. Reading the raw throughput (0.56 under water) would cut 44% of the refracted
// paths at each test and keep under 0.7 of the rays.
TEST(Physics, RussianRouletteDoesNotCutUnderwaterPathsForRefraction) {
  double kept[2];
  for (int k = 0; k < 2; ++k) {
    Scene sc = water_scene(400.0);
    sc.environment.ground = true;
    sc.environment.ground_depth = 1.0;
    sc.environment.ground_color = {1, 1, 1};
    sc.environment.water_ior = k == 0 ? kIor : 1.0;
    LightSettings sun;
    sun.direction = {0, 0, -1};
    sun.intensity = 3;
    sun.angle_deg = 0;
    sc.lights = {sun};
    test::look(sc, {0, 0, 5}, {0, 0, 0}, 1, {0, 1, 0});
    std::uint64_t rays[2];
    for (int rr : {0, 1}) {
      RenderSettings rs = test::tiny(4, 4, 1024, Caustics::Off, 3);
      rs.rr_depth = rr ? 1 : 64;
      FrameRenderer fr(sc, rs);
      Film film;
      rays[rr] = fr.render(1, film).rays;
    }
    kept[k] = double(rays[1]) / double(rays[0]);
  }
  EXPECT_GT(kept[0], 0.85) << "under water";
  EXPECT_NEAR(kept[0], kept[1], 0.03) << "under water " << kept[0] << ", ior 1 " << kept[1];
}

// (8) render.clamp (Cycles' sample clamp): the plane of (3) at normal incidence, whose only
// contribution is the sun's next-event estimate a E / pi (sum of components 0.955): a limit
// of 0.5 scales every pixel to the sum 0.5 with its hue kept; a limit of 2 (above it) and 0
// (off) change nothing.
TEST(Physics, ClampScalesAContributionToItsLimit) {
  Scene sc = water_scene(0.01);
  sc.surface.shape.placement.position = {3000, 0, 1};
  sc.environment.ground = true;
  sc.environment.ground_depth = 1;
  sc.environment.ground_color = {0.6, 0.4, 0.2};
  LightSettings sun;
  sun.direction = {0, 0, -1};
  sun.intensity = 2.5;
  sun.angle_deg = 0.5;
  sc.lights = {sun};
  test::look(sc, {0, -1, 2}, {0, 0, 0}, 10);
  const double e = 2.5 / kPiD, sum = 1.2 * e;
  for (double limit : {0.0, 0.5, 2.0}) {
    RenderSettings rs = test::tiny(4, 4, 16);
    rs.clamp = limit;
    const Film f = render(sc, rs);
    const double k = limit > 0 && limit < sum ? limit / sum : 1.0;
    for (const Rgb& p : f.beauty) {
      EXPECT_NEAR(p.x, 0.6 * e * k, 0.01 * 0.6 * e * k) << limit;
      EXPECT_NEAR(p.y, 0.4 * e * k, 0.01 * 0.4 * e * k) << limit;
      EXPECT_NEAR(p.z, 0.2 * e * k, 0.01 * 0.2 * e * k) << limit;
    }
  }
}

}  // namespace
}  // namespace wc
