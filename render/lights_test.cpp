// The lights against analytic answers: the sun's irradiance and cone, the sky's and the
// HDRI's densities against their sample histograms, HDRI importance sampling against uniform
// sampling, and light selection.
#include "render/lights.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "author/scene.h"
#include "core/error.h"
#include "render/distribution.h"
#include "render/sampler.h"
#include "render/sampling_test_util.h"
#include "render/texture.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Sun, FacingIrradianceIsTheIntensityTimesColour) {
  const Vec3f travel = normalize(Vec3f{0.3f, -0.2f, -1.f});
  const auto sun = make_sun(travel, {2.f, 3.f, 4.f}, 0.5f);
  EXPECT_FALSE(sun->is_delta());
  Sampler s(1, 0, 0, 0);
  const int n = 100000;
  for (double tilt : {0.0, 40.0, 75.0}) {
    // A surface tilted `tilt` degrees from facing the sun: E cos(tilt).
    const Vec3f to_sun = -travel;
    const ShadingFrame f(to_sun);
    const Vec3f normal = f.to_world(test::spherical(float(tilt * kDeg), 0.f));
    double e = 0;
    for (int i = 0; i < n; ++i) {
      const LightSample ls = sun->sample({}, s.get2d());
      ASSERT_GT(ls.pdf, 0.f);
      ASSERT_FALSE(ls.delta);
      EXPECT_TRUE(std::isinf(ls.distance));
      // What sample() returns is what a ray escaping along wi sees, with the same density.
      ASSERT_FLOAT_EQ(sun->eval_escaped(ls.wi).y, ls.L.y);
      ASSERT_FLOAT_EQ(sun->pdf(ls.wi), ls.pdf);
      e += ls.L.y * std::max(0.f, dot(ls.wi, normal)) / ls.pdf;
    }
    EXPECT_NEAR(e / n, 3.0 * std::cos(tilt * kDeg), 3e-4 * 3.0) << tilt;
  }
}

TEST(Sun, ConePdfIntegratesToOne) {
  // Monte Carlo over a cap of twice the sun's radius, drawn in a frame of its own.
  const Vec3f travel = normalize(Vec3f{-0.3f, -0.5f, -1.f});
  for (float angle : {0.5f, 5.f, 30.f}) {
    const auto sun = make_sun(travel, {1.f, 1.f, 1.f}, angle);
    const float cap = float(angle * kDeg);  // half-angle 2 x angle / 2
    const float cos_cap = std::cos(cap);
    const Vec3f axis = -travel;
    const Vec3f t = normalize(cross(axis, Vec3f{0.f, 1.f, 0.f}));
    const Vec3f b = cross(axis, t);
    Sampler s(2, 0, 0, 0);
    const int n = 400000;
    double sum = 0;
    int inside = 0;
    for (int i = 0; i < n; ++i) {
      const Vec3f l = sample_uniform_cone(s.get2d(), cos_cap);
      const Vec3f w = normalize(t * l.x + b * l.y + axis * l.z);
      const float p = sun->pdf(w);
      sum += p;
      inside += p > 0.f;
      EXPECT_EQ(p > 0.f, !is_black(sun->eval_escaped(w)));
    }
    const double omega = 2 * M_PI * (1 - double(std::cos(double(cap))));
    EXPECT_NEAR(sum / n * omega, 1.0, 0.01) << angle;
    EXPECT_NEAR(double(inside) / n, 0.25, 0.01) << angle;  // (r / 2r)^2 of the cap's area
  }
}

TEST(Sun, ZeroAngleIsADeltaLight) {
  const auto sun = make_sun({0.f, 0.f, -2.f}, {5.f, 5.f, 5.f}, 0.f);
  EXPECT_TRUE(sun->is_delta());
  const LightSample ls = sun->sample({1, 2, 3}, {0.3f, 0.7f});
  EXPECT_TRUE(ls.delta);
  EXPECT_FLOAT_EQ(ls.wi.z, 1.f);
  EXPECT_FLOAT_EQ(ls.L.x, 5.f);
  EXPECT_FLOAT_EQ(ls.pdf, 1.f);
  EXPECT_TRUE(is_black(sun->eval_escaped({0.f, 0.f, 1.f})));
  EXPECT_EQ(sun->pdf({0.f, 0.f, 1.f}), 0.f);
}

TEST(Point, InverseSquare) {
  const auto p = make_point({0.f, 0.f, 4.f}, {8.f, 8.f, 8.f});
  const LightSample ls = p->sample({0.f, 3.f, 0.f}, {0.5f, 0.5f});
  EXPECT_TRUE(ls.delta);
  EXPECT_FLOAT_EQ(ls.distance, 5.f);
  EXPECT_FLOAT_EQ(ls.L.x, 8.f / 25.f);
  EXPECT_NEAR(ls.wi.y, -0.6f, 1e-6f);
  EXPECT_NEAR(ls.wi.z, 0.8f, 1e-6f);
}

TEST(Sky, GradientAndDensity) {
  const auto sky = make_sky({0.2f, 0.4f, 0.8f}, {1.f, 1.f, 1.f});
  EXPECT_FLOAT_EQ(sky->eval_escaped({0.f, 0.f, 1.f}).z, 0.8f);
  EXPECT_FLOAT_EQ(sky->eval_escaped({1.f, 0.f, 0.f}).x, 1.f);
  EXPECT_FLOAT_EQ(sky->eval_escaped({0.6f, 0.f, -0.8f}).x, 1.f);  // below: the horizon
  Sampler s(3, 0, 0, 0);
  test::expect_histogram_matches(
      [&](int, Vec3f& w) {
        const LightSample ls = sky->sample({}, s.get2d());
        EXPECT_NEAR(ls.pdf, sky->pdf(ls.wi), 1e-5f);
        w = ls.wi;
        return ls.pdf > 0.f;
      },
      [&](const Vec3f& w) { return double(sky->pdf(w)); }, 300000, "sky", 0.02);
  // An overcast (uniform) sky of radiance L gives an upward plane the irradiance pi L.
  const auto grey = make_sky({0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f});
  double e = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const LightSample ls = grey->sample({}, s.get2d());
    e += ls.L.x * std::max(0.f, ls.wi.z) / ls.pdf;
  }
  EXPECT_NEAR(e / n, M_PI * 0.5, 0.01 * M_PI * 0.5);
}

// A map that is dark (0.05) but for one small bright patch (500) at row/column (py, px).
std::shared_ptr<const Texture> patch_map(int w, int h, int px, int py, int size) {
  std::vector<Rgb> t(std::size_t(w) * h, Rgb{0.05f, 0.05f, 0.05f});
  for (int y = py; y < py + size; ++y)
    for (int x = px; x < px + size; ++x) t[std::size_t(y) * w + x] = {500.f, 400.f, 300.f};
  return std::make_shared<Texture>(w, h, std::move(t));
}

TEST(Hdri, PdfIntegratesToOneAndMatchesTheSamples) {
  const auto map = patch_map(64, 32, 40, 10, 3);
  const auto env = make_hdri(map, 1.f, 30.f);
  // Numerical integral of pdf over the sphere.
  test::SphereBins bins{64, 128};
  double total = 0;
  for (double v : bins.integrate([&](const Vec3f& w) { return double(env->pdf(w)); }, 8))
    total += v;
  EXPECT_NEAR(total, 1.0, 0.01);
  Sampler s(4, 0, 0, 0);
  // sample() and pdf()/eval_escaped() agree on every sample but for the rare one rounded
  // across a cell's edge on the way from (u, v) to a float direction and back.
  int pdf_off = 0, radiance_off = 0;
  const int n = 400000;
  test::expect_histogram_matches(
      [&](int, Vec3f& w) {
        const LightSample ls = env->sample({}, s.get2d());
        if (!(ls.pdf > 0.f)) return false;
        pdf_off += std::abs(ls.pdf - env->pdf(ls.wi)) > 1e-3f * ls.pdf;
        radiance_off += std::abs(ls.L.x - env->eval_escaped(ls.wi).x) > 1e-3f * ls.L.x + 1e-5f;
        w = ls.wi;
        return true;
      },
      [&](const Vec3f& w) { return double(env->pdf(w)); }, n, "hdri", 0.03, {16, 32}, 24);
  EXPECT_LE(pdf_off, n / 10000);
  EXPECT_LE(radiance_off, n / 10000);
}

TEST(Hdri, MappingAndRotation) {
  // One bright texel column: the map's centre column (u = 0.5) looks along +x, rotated by
  // hdri_rotation about +z; the top row is the zenith.
  std::vector<Rgb> t(16 * 8, Rgb{0.f, 0.f, 0.f});
  for (int y = 0; y < 8; ++y) t[std::size_t(y) * 16 + 8] = {1.f, 1.f, 1.f};  // u in [0.5, 0.5625)
  t[0] = {0.f, 0.f, 7.f};  // top-left: near the zenith
  const auto map = std::make_shared<Texture>(16, 8, std::move(t));
  const float phi_c = -(0.5f + 8.5f / 16.f - 1.f) * 2.f * kPi;  // column 8's centre: phi
  const auto env = make_hdri(map, 2.f, 0.f);
  EXPECT_NEAR(env->eval_escaped({std::cos(phi_c), std::sin(phi_c), 0.f}).x, 2.f, 1e-4f);
  const auto turned = make_hdri(map, 1.f, 90.f);
  const float phi_t = phi_c + 0.5f * kPi;
  EXPECT_NEAR(turned->eval_escaped({std::cos(phi_t), std::sin(phi_t), 0.f}).x, 1.f, 1e-4f);
  EXPECT_GT(env->eval_escaped({0.f, 0.f, 1.f}).z, 0.f);  // the zenith row sees texel 0
}

TEST(Hdri, ImportanceSamplingBeatsUniformSampling) {
  // Irradiance on an upward plane from a dark map with one small bright patch: both
  // estimators agree with the numerical integral, and importance sampling has >= 10x lower
  // variance at equal sample count.
  const auto map = patch_map(128, 64, 20, 12, 2);
  const auto env = make_hdri(map, 1.f, 0.f);
  test::SphereBins bins{256, 512};
  double ref = 0;
  for (double v : bins.integrate(
           [&](const Vec3f& w) { return double(env->eval_escaped(w).x) * std::max(0.f, w.z); }, 4))
    ref += v;
  const int n = 400000;
  Sampler si(5, 0, 0, 0), su(6, 0, 0, 0);
  double mi = 0, mi2 = 0, mu = 0, mu2 = 0;
  for (int i = 0; i < n; ++i) {
    const LightSample ls = env->sample({}, si.get2d());
    const double x = ls.pdf > 0.f ? ls.L.x * std::max(0.f, ls.wi.z) / ls.pdf : 0.0;
    mi += x;
    mi2 += x * x;
    const Vec2f u = su.get2d();
    const float z = 1.f - 2.f * u.x, r = std::sqrt(std::max(0.f, 1.f - z * z));
    const Vec3f w{r * std::cos(2 * kPi * u.y), r * std::sin(2 * kPi * u.y), z};
    const double y = env->eval_escaped(w).x * std::max(0.f, w.z) * 4.0 * M_PI;
    mu += y;
    mu2 += y * y;
  }
  mi /= n, mu /= n;
  const double vi = mi2 / n - mi * mi, vu = mu2 / n - mu * mu;
  const double se = std::sqrt(vi / n + vu / n);
  EXPECT_NEAR(mi, mu, 4 * se);
  EXPECT_NEAR(mi, ref, 0.01 * ref);
  EXPECT_NEAR(mu, ref, 4 * std::sqrt(vu / n));
  EXPECT_GE(vu / vi, 10.0) << "variance uniform " << vu << ", importance " << vi;
}

TEST(Distribution, SamplesFollowTheWeights) {
  const Distribution1D d({0.f, 1.f, 3.f, 0.f});
  EXPECT_DOUBLE_EQ(d.integral(), 1.0);
  Sampler s(7, 0, 0, 0);
  int c[4] = {0, 0, 0, 0};
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    float pdf;
    int cell;
    const float x = d.sample(s.get1d(), &pdf, &cell);
    ASSERT_EQ(cell, int(x * 4));
    ASSERT_FLOAT_EQ(pdf, d.pdf(x));
    ++c[cell];
  }
  EXPECT_EQ(c[0], 0);
  EXPECT_EQ(c[3], 0);
  EXPECT_NEAR(c[2] / double(n), 0.75, 0.01);
  EXPECT_FLOAT_EQ(d.pdf_cell(2), 3.f);  // 3 / mean 1
  EXPECT_THROW(Distribution1D({1.f, -1.f}), Error);
}

TEST(LightSet, SelectionByPowerAndTheSums) {
  std::vector<std::unique_ptr<Light>> l;
  l.push_back(make_sun({0.f, 0.f, -1.f}, {1.f, 1.f, 1.f}, 10.f));
  l.push_back(make_sun({1.f, 0.f, -1.f}, {3.f, 3.f, 3.f}, 10.f));
  l.push_back(make_sky({0.f, 0.f, 0.f}, {0.f, 0.f, 0.f}));  // emits nothing: left out
  const LightSet set(std::move(l));
  ASSERT_EQ(set.lights().size(), 2u);
  Sampler s(8, 0, 0, 0);
  int first = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const LightSample ls = set.sample({}, s.get1d(), s.get2d());
    first += ls.wi.z > std::cos(5.5f * float(kDeg));  // inside the first sun's cone
    // pdf(): the selection-weighted sum of the lights' densities (the cones do not overlap).
    ASSERT_NEAR(ls.pdf, set.pdf(ls.wi), 1e-3f * ls.pdf);
    ASSERT_FLOAT_EQ(set.escaped(ls.wi).x, ls.L.x);
  }
  EXPECT_NEAR(first / double(n), 0.25, 0.01);
}

TEST(LightSet, FromASceneAndAnEmptyLightList) {
  Scene sc;
  sc.lights.clear();  // no light but the environment
  sc.environment.sky_zenith = sc.environment.sky_horizon = {1, 1, 1};
  const LightSet only_sky(sc);
  ASSERT_EQ(only_sky.lights().size(), 1u);
  EXPECT_FLOAT_EQ(only_sky.escaped({0.f, 0.6f, -0.8f}).x, 1.f);
  sc.lights.push_back(LightSettings{});
  sc.lights.back().intensity = 2;
  sc.lights.back().angle_deg = 0;
  const LightSet sun_and_sky(sc);
  ASSERT_EQ(sun_and_sky.lights().size(), 2u);
  EXPECT_TRUE(sun_and_sky.lights()[0]->is_delta());
}

TEST(LightSet, MissingOrCorruptHdriNamesTheFile) {
  Scene sc;
  const test_support::TempDir tmp("wc_lights_test");
  const auto& dir = tmp.path;
  sc.environment.hdri = dir / "missing.exr";
  try {
    LightSet set(sc);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.exr"), std::string::npos) << e.what();
  }
  const auto bad = dir / "corrupt.exr";
  {
    std::FILE* f = std::fopen(bad.c_str(), "wb");
    ASSERT_TRUE(f);
    std::fputs("not an image at all", f);
    std::fclose(f);
  }
  sc.environment.hdri = bad;
  try {
    LightSet set(sc);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt.exr"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wc
