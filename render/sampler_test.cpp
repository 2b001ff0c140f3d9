// The sampler: a pure function of (seed, pixel, sample index), uniform; and its warps.
#include "render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "render/rgb.h"

namespace wc {
namespace {

std::vector<float> stream(std::uint64_t seed, int px, int py, int si, int n = 16) {
  Sampler s(seed, px, py, si);
  std::vector<float> v(n);
  for (float& x : v) x = s.get1d();
  return v;
}

TEST(Sampler, SameInputsSameStream) {
  EXPECT_EQ(stream(7, 10, 20, 3), stream(7, 10, 20, 3));
  // Creating other samplers in between changes nothing (no hidden global state).
  const auto a = stream(1, 2, 3, 4);
  (void)stream(9, 9, 9, 9);
  EXPECT_EQ(a, stream(1, 2, 3, 4));
}

TEST(Sampler, EachInputChangesTheStream) {
  const auto base = stream(0, 5, 6, 0);
  EXPECT_NE(base, stream(1, 5, 6, 0));  // --seed
  EXPECT_NE(base, stream(0, 6, 5, 0));  // swapped pixel
  EXPECT_NE(base, stream(0, 5, 7, 0));
  EXPECT_NE(base, stream(0, 5, 6, 1));  // next sample index
}

TEST(Sampler, SuccessiveSampleIndicesDoNotOverlap) {
  // sample i + 1 starts 65536 draws after sample i: its first values are not a shifted copy.
  const auto a = stream(3, 1, 1, 0, 64), b = stream(3, 1, 1, 1, 64);
  std::set<float> sa(a.begin(), a.end());
  int common = 0;
  for (float x : b) common += int(sa.count(x));
  EXPECT_LE(common, 1);
}

TEST(Sampler, UniformAcrossPixelsAndWithinAStream) {
  // First draws over a 256x256 image, and 65536 draws of one stream: chi-square over 64 bins.
  for (int mode = 0; mode < 2; ++mode) {
    std::vector<int> bins(64, 0);
    const int n = 256 * 256;
    double sum = 0;
    Sampler one(42, 0, 0, 0);
    for (int k = 0; k < n; ++k) {
      const float x = mode == 0 ? Sampler(42, k % 256, k / 256, 0).get1d() : one.get1d();
      ASSERT_GE(x, 0.f);
      ASSERT_LT(x, 1.f);
      ++bins[int(x * 64)];
      sum += x;
    }
    double chi2 = 0;
    const double e = n / 64.0;
    for (int c : bins) chi2 += (c - e) * (c - e) / e;
    EXPECT_LT(chi2, 110.0) << "mode " << mode;  // 63 dof: p ~ 0.0002
    EXPECT_NEAR(sum / n, 0.5, 0.005);
  }
}

TEST(Sampler, TwoDimensionsAreIndependent) {
  // Pairs from get2d fill an 8x8 grid evenly.
  std::vector<int> bins(64, 0);
  const int n = 64 * 1000;
  for (int k = 0; k < n; ++k) {
    Sampler s(5, k % 300, k / 300, 0);
    const Vec2f u = s.get2d();
    ++bins[int(u.x * 8) * 8 + int(u.y * 8)];
  }
  double chi2 = 0;
  for (int c : bins) chi2 += (c - 1000.0) * (c - 1000.0) / 1000.0;
  EXPECT_LT(chi2, 110.0);
}

TEST(Warps, CosineHemisphereHasTheCosineMoments) {
  Sampler s(1, 0, 0, 0);
  double mz = 0, mz2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Vec3f w = sample_cosine_hemisphere(s.get2d());
    ASSERT_NEAR(length(w), 1.f, 1e-5f);
    ASSERT_GE(w.z, 0.f);
    mz += w.z;
    mz2 += w.z * w.z;
  }
  EXPECT_NEAR(mz / n, 2.0 / 3.0, 0.003);  // E[cos] under cos/pi
  EXPECT_NEAR(mz2 / n, 0.5, 0.003);       // E[cos^2]
}

TEST(Warps, DiskIsUniform) {
  Sampler s(2, 0, 0, 0);
  int inner = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Vec2f d = sample_uniform_disk(s.get2d());
    const float r2 = d.x * d.x + d.y * d.y;
    ASSERT_LE(r2, 1.f + 1e-6f);
    inner += r2 < 0.25f;
  }
  EXPECT_NEAR(double(inner) / n, 0.25, 0.004);  // area fraction of radius 1/2
}

TEST(Warps, ConeIsUniformInItsSolidAngle) {
  const float cos_max = std::cos(0.3f);
  Sampler s(3, 0, 0, 0);
  int lower = 0;
  const int n = 200000;
  const float cos_mid = 0.5f * (1.f + cos_max);  // splits the cap's solid angle in half
  for (int i = 0; i < n; ++i) {
    const Vec3f w = sample_uniform_cone(s.get2d(), cos_max);
    ASSERT_NEAR(length(w), 1.f, 1e-5f);
    ASSERT_GE(w.z, cos_max - 1e-6f);
    lower += w.z < cos_mid;
  }
  EXPECT_NEAR(double(lower) / n, 0.5, 0.004);
}

TEST(Mis, PowerHeuristic) {
  EXPECT_FLOAT_EQ(power_heuristic(1.f, 1.f), 0.5f);
  EXPECT_FLOAT_EQ(power_heuristic(3.f, 1.f), 0.9f);
  EXPECT_FLOAT_EQ(power_heuristic(0.f, 0.f), 0.f);
}

}  // namespace
}  // namespace wc
