// Adaptive sampling (render/adaptive.h, render.adaptive): the error estimate on samples of
// known variance, the rounds, and rendered frames: a pixel of flat sky stops at min_spp, a
// noisy one goes on, every pixel that stopped early is below the threshold, each pixel's value
// is exactly that of a fixed-spp render at its own count, and the thread count changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/parallel.h"
#include "render/adaptive.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

TEST(Adaptive, ErrorOfTwoSamplesByHand) {
  PixelError e;
  EXPECT_TRUE(std::isinf(relative_error(e)));
  e.add_value(1.0);
  EXPECT_TRUE(std::isinf(relative_error(e)));
  e.add_value(3.0);
  // mean 2, s^2 = ((1-2)^2 + (3-2)^2) / 1 = 2, variance of the mean 2 / 2 = 1: error 1 / 2.
  EXPECT_DOUBLE_EQ(e.mean, 2.0);
  EXPECT_DOUBLE_EQ(relative_error(e), 0.5);
  // An RGB sample counts by its luminance (Rec. 709 weights).
  PixelError g;
  g.add(Rgb{0, 1, 0});
  g.add(Rgb{0, 3, 0});
  EXPECT_NEAR(g.mean, 2 * 0.7152, 1e-6);
  EXPECT_NEAR(relative_error(g), 0.5, 1e-6);
}

TEST(Adaptive, ErrorOfKnownVariance) {
  // Exponential samples of mean mu: standard deviation mu, so the relative standard error of
  // the mean of n is 1 / sqrt(n) whatever mu (above the floor).
  std::mt19937_64 rng(7);
  for (const double mu : {0.05, 1.0, 40.0}) {
    std::exponential_distribution<double> d(1.0 / mu);
    PixelError e;
    const int n = 40000;
    for (int i = 0; i < n; ++i) e.add_value(d(rng));
    EXPECT_NEAR(relative_error(e), 1.0 / std::sqrt(n), 0.03 / std::sqrt(n)) << mu;
  }
  // Below the floor the error is relative to kAdaptiveFloor: uniform on [0, 2m], m = 0.001,
  // standard deviation 2m / sqrt(12).
  std::uniform_real_distribution<double> u(0.0, 0.002);
  PixelError dark;
  const int n = 40000;
  for (int i = 0; i < n; ++i) dark.add_value(u(rng));
  const double expect = 0.002 / std::sqrt(12.0) / std::sqrt(n) / kAdaptiveFloor;
  EXPECT_NEAR(relative_error(dark), expect, 0.02 * expect);
  // Constant samples: no error.
  PixelError flat;
  for (int i = 0; i < 16; ++i) flat.add_value(0.4);
  EXPECT_LT(relative_error(flat), 1e-12);
  EXPECT_TRUE(adaptive_converged(flat, 0.01, 16));
  EXPECT_FALSE(adaptive_converged(flat, 0.01, 17));
}

TEST(Adaptive, ChecksInRounds) {
  EXPECT_EQ(next_adaptive_check(0, 16, 256), 16);
  EXPECT_EQ(next_adaptive_check(16, 16, 256), 16 + kAdaptiveRound);
  EXPECT_EQ(next_adaptive_check(20, 20, 256), 20 + kAdaptiveRound);
  EXPECT_EQ(next_adaptive_check(250, 16, 256), 256);
  EXPECT_EQ(next_adaptive_check(0, 64, 32), 32);  // min_spp past spp: spp
}

bool same_bytes(const auto& a, const auto& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

// Wavy water under a sun and the sky, seen obliquely so that the top rows see only the sky.
struct Lake {
  test_support::TempDir tmp{"adaptive"};
  Scene scene;
  Lake() {
    test::PatchSpec p;
    p.height_fn = [](int x, int y, int) { return 0.08f * std::sin(0.9f * x - 0.4f * y); };
    scene = test::make_test_scene(
        tmp, p,
        {{"camera", {{"position", {0, -3, 0.6}}, {"look_at", {0, 0, 0.4}}, {"fov", 50}}},
         {"lights", {{{"type", "sun"}, {"direction", {-0.3, 0.5, -1}}, {"intensity", 3}}}},
         {"environment", {{"ground_depth", 0.3}}}},
        2.0);
  }
  Film render(int spp, double threshold, int min_spp = 16) const {
    RenderSettings rs = test::tiny(24, 16, spp, Caustics::Off, 6, 3);
    rs.adaptive_threshold = threshold;
    rs.adaptive_min_spp = min_spp;
    Film f;
    FrameRenderer(scene, rs).render(1, f);
    return f;
  }
};

TEST(Adaptive, FlatSkyStopsAtMinSppNoisyWaterGoesOn) {
  const Lake lake;
  const int spp = 256, min_spp = 16;
  const double threshold = 0.01;
  const Film f = lake.render(spp, threshold, min_spp);
  ASSERT_EQ(f.samples.size(), f.beauty.size());
  int sky = 0, sky_stopped = 0, hit = 0, hit_on = 0;
  for (std::size_t k = 0; k < f.beauty.size(); ++k) {
    EXPECT_GE(f.samples[k], float(min_spp));
    EXPECT_LE(f.samples[k], float(spp));
    if (f.z[k] >= kNoHitZ) {  // every sample saw the sky: a smooth gradient, no noise
      ++sky;
      sky_stopped += f.samples[k] == float(min_spp);
    } else {
      ++hit;
      hit_on += f.samples[k] > float(min_spp);
    }
    // Stopped before spp: its error was below the threshold; at spp it may be above.
    if (f.samples[k] < float(spp)) {
      EXPECT_LT(f.error[k], threshold) << k;
    }
  }
  ASSERT_GT(sky, 24);
  EXPECT_EQ(sky_stopped, sky);
  ASSERT_GT(hit, 100);
  EXPECT_GT(hit_on, hit / 2);  // the water and the bed through it are noisy at 16 spp
  // Some water pixels still above the threshold took every sample.
  int capped = 0;
  for (std::size_t k = 0; k < f.beauty.size(); ++k) capped += f.samples[k] == float(spp);
  EXPECT_GT(capped, 0);
}

TEST(Adaptive, EachPixelIsTheFixedSppRenderAtItsCount) {
  const Lake lake;
  const Film a = lake.render(48, 0.03, 16);
  const Film f16 = lake.render(16, 0), f32 = lake.render(32, 0), f48 = lake.render(48, 0);
  EXPECT_TRUE(f16.samples.empty());  // off: no sample layer
  int n16 = 0, n32 = 0, n48 = 0;
  for (std::size_t k = 0; k < a.beauty.size(); ++k) {
    const int n = int(a.samples[k]);
    const Film& ref = n == 16 ? f16 : n == 32 ? f32 : f48;
    ASSERT_TRUE(n == 16 || n == 32 || n == 48) << n;
    (n == 16 ? n16 : n == 32 ? n32 : n48)++;
    EXPECT_EQ(std::memcmp(&a.beauty[k], &ref.beauty[k], sizeof(Rgb)), 0) << k << " at " << n;
    EXPECT_EQ(a.albedo[k].x, ref.albedo[k].x) << k;
    EXPECT_EQ(a.z[k], ref.z[k]) << k;
  }
  EXPECT_GT(n16, 0);
  EXPECT_GT(n32 + n48, 0);
}

TEST(Adaptive, IdenticalForAnyThreadCount) {
  const Lake lake;
  set_thread_count(1);
  const Film one = lake.render(64, 0.02);
  set_thread_count(2);
  const Film two = lake.render(64, 0.02);
  set_thread_count(0);
  EXPECT_TRUE(same_bytes(one.beauty, two.beauty));
  EXPECT_TRUE(same_bytes(one.samples, two.samples));
  EXPECT_TRUE(same_bytes(one.albedo, two.albedo));
  EXPECT_TRUE(same_bytes(one.motion, two.motion));
}

}  // namespace
}  // namespace wc
