// The materials against analytic answers: Fresnel, Snell, total internal reflection, energy
// (white furnaces by Monte Carlo), sample() against pdf() and f(), reciprocity.
#include "render/bsdf.h"

#include <gtest/gtest.h>

#include <cmath>

#include "render/direct_light.h"
#include "render/sampler.h"
#include "render/sampling_test_util.h"
#include "render/texture.h"

namespace wc {
namespace {

// Fresnel by the other classical form (sines and tangents of the incident and refracted
// angles), in double: an independent reference for fresnel_dielectric.
double fresnel_reference(double theta_i, double eta) {
  if (theta_i == 0) return std::pow((eta - 1) / (eta + 1), 2);
  const double theta_t = std::asin(std::sin(theta_i) / eta);
  const double rs = std::sin(theta_i - theta_t) / std::sin(theta_i + theta_t);
  const double rp = std::tan(theta_i - theta_t) / std::tan(theta_i + theta_t);
  return 0.5 * (rs * rs + rp * rp);
}

double deg(double d) {
  return d * M_PI / 180.0;
}

SurfacePoint flat() {
  SurfacePoint sp;
  sp.ng = sp.n = {0.f, 0.f, 1.f};
  sp.uv = {0.5f, 0.5f};
  return sp;
}

TEST(Fresnel, NormalIncidenceOfWater) {
  // ((1.333 - 1) / (1.333 + 1))^2 = 0.020373...: the 0.0204.
  EXPECT_NEAR(fresnel_dielectric(1.f, 1.333f), 0.0204f, 0.0204f * 0.02f);
  EXPECT_NEAR(fresnel_dielectric(1.f, 1.333f), 0.0203733, 1e-6);
}

TEST(Fresnel, MatchesTheAnalyticCurve) {
  for (double a : {30.0, 60.0, 80.0, 89.0}) {
    const double ref = fresnel_reference(deg(a), 1.333);
    EXPECT_NEAR(fresnel_dielectric(float(std::cos(deg(a))), 1.333f), ref, 1e-5 + 1e-4 * ref)
        << a << " degrees";
  }
  // Tabulated values for water (n = 1.333): 30 deg 0.0214, 60 deg 0.0597, 80 deg 0.348.
  EXPECT_NEAR(fresnel_dielectric(float(std::cos(deg(30))), 1.333f), 0.0214, 1e-4);
  EXPECT_NEAR(fresnel_dielectric(float(std::cos(deg(60))), 1.333f), 0.0597, 1e-4);
  EXPECT_NEAR(fresnel_dielectric(float(std::cos(deg(80))), 1.333f), 0.348, 1e-3);
}

TEST(Fresnel, TotalInternalReflectionPastTheCriticalAngle) {
  const double critical = std::asin(1 / 1.333);  // 48.6 degrees
  EXPECT_EQ(fresnel_dielectric(float(std::cos(critical + 0.01)), 1.f / 1.333f), 1.f);
  EXPECT_LT(fresnel_dielectric(float(std::cos(critical - 0.01)), 1.f / 1.333f), 1.f);
  // From inside, below the critical angle: the reciprocal of the outside value at the
  // refracted angle (Stokes).
  const double ti = deg(30), tt = std::asin(std::sin(ti) * 1.333);
  EXPECT_NEAR(fresnel_dielectric(float(std::cos(ti)), 1.f / 1.333f), fresnel_reference(tt, 1.333),
              1e-5);
  // A negative cosine means the other side: the same as inverting eta.
  EXPECT_FLOAT_EQ(fresnel_dielectric(-0.5f, 1.333f), fresnel_dielectric(0.5f, 1.f / 1.333f));
}

TEST(Dielectric, ReflectsWithFresnelAndRefractsBySnell) {
  const auto water = make_dielectric(1.333f);
  EXPECT_TRUE(water->is_specular());
  const SurfacePoint sp = flat();
  for (double a : {0.0, 30.0, 60.0, 80.0}) {
    const Vec3f wo{float(std::sin(deg(a))), 0.f, float(std::cos(deg(a)))};
    const double F = fresnel_reference(deg(a), 1.333);
    Sampler s(11, 0, 0, 0);
    const int n = 200000;
    double refl = 0, trans = 0;
    for (int i = 0; i < n; ++i) {
      const BsdfSample b = water->sample(wo, sp, s.get1d(), s.get2d());
      ASSERT_TRUE(b.valid);
      ASSERT_TRUE(b.specular);
      if (!b.transmitted) {
        ASSERT_NEAR(b.wi.x, -wo.x, 1e-5f);
        ASSERT_NEAR(b.wi.z, wo.z, 1e-5f);
        refl += b.weight.x;
      } else {
        // Snell: sin_t = sin_i / eta, into the water; radiance scaled by 1 / eta^2.
        ASSERT_NEAR(-b.wi.x, std::sin(deg(a)) / 1.333, 1e-5);
        ASSERT_LT(b.wi.z, 0.f);
        ASSERT_NEAR(b.weight.x, 1.f / (1.333f * 1.333f), 1e-6f);
        trans += b.weight.x * 1.333 * 1.333;  // undo the radiance scaling: energy
      }
    }
    EXPECT_NEAR(refl / n, F, 4 * std::sqrt(F * (1 - F) / n) + 1e-6) << a;
    EXPECT_NEAR((refl + trans) / n, 1.0, 1e-6) << a;  // R + T = 1: no energy lost or made
  }
}

TEST(Dielectric, TotalInternalReflectionFromInside) {
  const auto water = make_dielectric(1.333f);
  const SurfacePoint sp = flat();
  const Vec3f wo{float(std::sin(deg(60))), 0.f, -float(std::cos(deg(60)))};  // below: inside
  Sampler s(12, 0, 0, 0);
  for (int i = 0; i < 1000; ++i) {
    const BsdfSample b = water->sample(wo, sp, s.get1d(), s.get2d());
    ASSERT_TRUE(b.valid);
    EXPECT_FALSE(b.transmitted);
    EXPECT_LT(b.wi.z, 0.f);
    EXPECT_FLOAT_EQ(b.weight.x, 1.f);
  }
  // Below the critical angle a path leaving the water is weighted eta^2 (radiance).
  const Vec3f up{0.f, 0.f, -1.f};
  for (int i = 0; i < 100; ++i) {
    const BsdfSample b = water->sample(up, sp, 0.99f, {0.5f, 0.5f});
    ASSERT_TRUE(b.transmitted);
    EXPECT_NEAR(b.weight.x, 1.333f * 1.333f, 1e-5f);
    EXPECT_NEAR(b.wi.z, 1.f, 1e-6f);
  }
}

// The directional albedo int f |cos| dw by uniform sampling of the sphere (independent of
// the BSDF's own sampling).
Rgb albedo_uniform(const Bsdf& b, const Vec3f& wo, const SurfacePoint& sp, int n) {
  Sampler s(21, 0, 0, 0);
  Rgb sum{};
  for (int i = 0; i < n; ++i) {
    const Vec2f u = s.get2d();
    const float z = 1.f - 2.f * u.x, r = std::sqrt(std::max(0.f, 1.f - z * z));
    const Vec3f wi{r * std::cos(2 * kPi * u.y), r * std::sin(2 * kPi * u.y), z};
    sum += b.f(wo, wi, sp) * (std::abs(wi.z) * 4.f * kPi);
  }
  return sum / float(n);
}

// The same by the BSDF's sampling: the mean of the weights.
Rgb albedo_sampled(const Bsdf& b, const Vec3f& wo, const SurfacePoint& sp, int n) {
  Sampler s(22, 0, 0, 0);
  Rgb sum{};
  for (int i = 0; i < n; ++i) {
    const BsdfSample r = b.sample(wo, sp, s.get1d(), s.get2d());
    if (r.valid) sum += r.weight;
  }
  return sum / float(n);
}

TEST(Lambert, WhiteFurnace) {
  const auto white = make_lambert({1.f, 1.f, 1.f});
  const SurfacePoint sp = flat();
  for (double a : {0.0, 45.0, 85.0}) {
    const Vec3f wo{float(std::sin(deg(a))), 0.f, float(std::cos(deg(a)))};
    EXPECT_NEAR(albedo_uniform(*white, wo, sp, 400000).x, 1.f, 0.01f) << a;
    EXPECT_NEAR(albedo_sampled(*white, wo, sp, 10000).x, 1.f, 1e-5f) << a;
    // Two-sided: seen from below, the same.
    EXPECT_NEAR(albedo_uniform(*white, {wo.x, wo.y, -wo.z}, sp, 400000).x, 1.f, 0.01f) << a;
  }
  const auto grey = make_lambert({0.3f, 0.5f, 0.7f});
  EXPECT_NEAR(albedo_uniform(*grey, {0, 0, 1}, sp, 400000).z, 0.7f, 0.007f);
}

TEST(Lambert, TextureScalesTheAlbedo) {
  auto tex = std::make_shared<Texture>(1, 1, std::vector<Rgb>{{0.5f, 0.25f, 1.f}});
  const auto b = make_lambert({1.f, 1.f, 1.f}, tex);
  const Rgb a = b->albedo(flat());
  EXPECT_FLOAT_EQ(a.x, 0.5f);
  EXPECT_FLOAT_EQ(a.y, 0.25f);
  EXPECT_FLOAT_EQ(b->f({0, 0, 1}, {0, 0.6f, 0.8f}, flat()).x, 0.5f / kPi);
}

// sample() against pdf() and f(): the histogram of sampled directions follows pdf(), each
// sample's pdf and weight are pdf() and f |cos| / pdf().
void expect_sampling_consistent(const Bsdf& b, const Vec3f& wo, const SurfacePoint& sp,
                                const std::string& what) {
  Sampler s(31, 0, 0, 0);
  test::expect_histogram_matches(
      [&](int, Vec3f& w) {
        const BsdfSample r = b.sample(wo, sp, s.get1d(), s.get2d());
        if (!r.valid) return false;
        const float p = b.pdf(wo, r.wi, sp);
        EXPECT_NEAR(r.pdf, p, 1e-3f * p + 1e-6f) << what;
        const Rgb expect = b.f(wo, r.wi, sp) * (std::abs(r.wi.z) / p);
        EXPECT_NEAR(r.weight.x, expect.x, 1e-3f * expect.x + 1e-6f) << what;
        w = r.wi;
        return true;
      },
      [&](const Vec3f& w) { return double(b.pdf(wo, w, sp)); }, 400000, what, 0.03);
}

TEST(Lambert, SamplesFollowThePdf) {
  const auto b = make_lambert({0.8f, 0.8f, 0.8f});
  expect_sampling_consistent(*b, {0.6f, 0.f, 0.8f}, flat(), "lambert");
}

TEST(Ggx, SamplesFollowThePdf) {
  for (float rough : {0.4f, 0.7f}) {
    const auto b = make_ggx({0.5f, 0.5f, 0.5f}, {0.04f, 0.04f, 0.04f}, rough);
    for (double a : {20.0, 70.0}) {
      const Vec3f wo{float(std::sin(deg(a))), 0.f, float(std::cos(deg(a)))};
      expect_sampling_consistent(*b, wo, flat(),
                                 "ggx r=" + std::to_string(rough) + " at " + std::to_string(a));
    }
  }
}

TEST(Ggx, EnergyIsConservedAndTheEstimatorsAgree) {
  const SurfacePoint sp = flat();
  for (float rough : {0.2f, 0.5f, 1.f}) {
    for (double a : {0.0, 45.0, 80.0}) {
      const Vec3f wo{float(std::sin(deg(a))), 0.f, float(std::cos(deg(a)))};
      // White base, water-like F0: the furnace may lose (single scattering) but never gain.
      const auto b = make_ggx({1.f, 1.f, 1.f}, {0.04f, 0.04f, 0.04f}, rough);
      const float uni = albedo_uniform(*b, wo, sp, 400000).x;
      const float smp = albedo_sampled(*b, wo, sp, 200000).x;
      EXPECT_LE(smp, 1.005f) << rough << " " << a;
      // Away from grazing little is lost; at 80 degrees Fresnel and masking take their share.
      EXPECT_GE(smp, a < 60 ? 0.85f : 0.5f) << rough << " " << a;
      EXPECT_NEAR(uni, smp, 0.03f * smp) << rough << " " << a;
    }
  }
  // A perfect mirror-coloured lobe (F0 = 1, black base), rough 0.2, at normal incidence:
  // only Smith's masking loses energy (a few percent at this roughness).
  const auto metal = make_ggx({0.f, 0.f, 0.f}, {1.f, 1.f, 1.f}, 0.2f);
  const float m = albedo_sampled(*metal, {0, 0, 1}, sp, 200000).x;
  EXPECT_LE(m, 1.001f);
  EXPECT_GE(m, 0.95f);
}

TEST(Bsdf, Reciprocity) {
  const SurfacePoint sp = flat();
  const auto lambert = make_lambert({0.7f, 0.7f, 0.7f});
  const auto ggx = make_ggx({0.4f, 0.5f, 0.6f}, {0.04f, 0.05f, 0.06f}, 0.35f);
  Sampler s(41, 0, 0, 0);
  for (int i = 0; i < 1000; ++i) {
    const Vec3f a = sample_cosine_hemisphere(s.get2d()), b = sample_cosine_hemisphere(s.get2d());
    for (const Bsdf* m : {lambert.get(), ggx.get()}) {
      const Rgb ab = m->f(a, b, sp), ba = m->f(b, a, sp);
      EXPECT_NEAR(ab.x, ba.x, 1e-5f * std::max(1.f, ab.x));
      EXPECT_NEAR(ab.z, ba.z, 1e-5f * std::max(1.f, ab.z));
    }
  }
}

TEST(Bsdf, NoLightThroughOpaqueSurfaces) {
  const SurfacePoint sp = flat();
  const auto ggx = make_ggx({1.f, 1.f, 1.f}, {0.04f, 0.04f, 0.04f}, 0.5f);
  const auto lambert = make_lambert({1.f, 1.f, 1.f});
  for (const Bsdf* m : {lambert.get(), ggx.get()}) {
    EXPECT_TRUE(is_black(m->f({0, 0.6f, 0.8f}, {0, 0.6f, -0.8f}, sp)));
    EXPECT_EQ(m->pdf({0, 0.6f, 0.8f}, {0, 0.6f, -0.8f}, sp), 0.f);
  }
}

TEST(BeerLambert, Transmittance) {  // absorb(), render/direct_light.h
  const Rgb t = absorb({0.5f, 1.f, 0.f}, 2.f);
  EXPECT_NEAR(t.x, std::exp(-1.f), 1e-6f);
  EXPECT_NEAR(t.y, std::exp(-2.f), 1e-6f);
  EXPECT_EQ(t.z, 1.f);
  // A light at infinity seen from inside the water: absorbing channels go to 0, a clear one
  // stays 1 (not 0 * inf).
  const Rgb far = absorb({0.5f, 0.f, 0.f}, INFINITY);
  EXPECT_EQ(far.x, 0.f);
  EXPECT_EQ(far.y, 1.f);
}

}  // namespace
}  // namespace wc
