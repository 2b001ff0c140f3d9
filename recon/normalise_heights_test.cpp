// Height normalisation (thesis eqs. 3.8, 3.9 and method.md's clip-wide robust rescale).
#include "recon/normalise_heights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/error.h"

namespace wc {
namespace {

std::vector<Field> random_clip(int w, int h, int t, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(3.0f, 20.0f);
  std::vector<Field> clip;
  for (int k = 0; k < t; ++k) {
    Field f(w, h);
    for (std::size_t i = 0; i < f.size(); ++i) f.data()[i] = g(rng);
    clip.push_back(std::move(f));
  }
  return clip;
}

// numpy's default percentile: linear between the sorted values at ⌊pos⌋ and ⌊pos⌋ + 1.
double reference_percentile(std::vector<float> all, double pct) {
  std::sort(all.begin(), all.end());
  const double pos = pct / 100.0 * double(all.size() - 1);
  const std::size_t i = std::size_t(std::floor(pos));
  const double frac = pos - double(i);
  const double next = i + 1 < all.size() ? all[i + 1] : all[i];
  return all[i] + frac * (next - all[i]);
}

TEST(NormaliseHeights, PercentilesMatchSortedReference) {
  const auto clip = random_clip(37, 23, 11, 7);
  std::vector<float> all;
  for (const Field& f : clip) all.insert(all.end(), f.data(), f.data() + f.size());
  for (auto [lo, hi] : {std::pair{0.5, 99.5}, std::pair{0.0, 100.0}, std::pair{10.0, 90.0},
                        std::pair{50.0, 50.0}, std::pair{1.234, 98.7}}) {
    const HeightRange r = robust_range(clip, lo, hi);
    EXPECT_FLOAT_EQ(r.lo, float(reference_percentile(all, lo))) << lo;
    EXPECT_FLOAT_EQ(r.hi, float(reference_percentile(all, hi))) << hi;
  }
}

TEST(NormaliseHeights, PercentilesWithTiesAndOutliers) {
  // Mostly one value with a few extreme outliers: the histogram's bins are then very
  // unbalanced, and the 0.5/99.5 percentiles must ignore the outliers.
  std::vector<Field> clip(3, Field(20, 10, 2.0f));
  clip[0](0, 0) = -1e6f;
  clip[1](3, 4) = 1e6f;
  clip[2](5, 5) = 2.5f;
  clip[2](6, 5) = NAN;  // ignored
  const HeightRange r = robust_range(clip);
  EXPECT_FLOAT_EQ(r.lo, 2.0f);
  EXPECT_FLOAT_EQ(r.hi, 2.0f);
  const HeightRange full = robust_range(clip, 0, 100);
  EXPECT_FLOAT_EQ(full.lo, -1e6f);
  EXPECT_FLOAT_EQ(full.hi, 1e6f);
}

TEST(NormaliseHeights, RejectsBadPercentilesAndEmptyClips) {
  const auto clip = random_clip(4, 4, 2, 1);
  EXPECT_THROW(robust_range(clip, 60, 40), Error);
  EXPECT_THROW(robust_range(clip, -1, 40), Error);
  EXPECT_THROW(robust_range(clip, 1, 101), Error);
  EXPECT_THROW(robust_range({}, 1, 99), Error);
}

TEST(NormaliseHeights, RescaleMapsRangeToUnitClamped) {
  Field f(5, 1);
  const float v[5] = {-10, 2, 4.5f, 7, 30};
  for (int x = 0; x < 5; ++x) f(x, 0) = v[x];
  rescale_to_unit(f, {2.0f, 7.0f});
  EXPECT_FLOAT_EQ(f(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(f(1, 0), 0.0f);
  EXPECT_FLOAT_EQ(f(2, 0), 0.5f);
  EXPECT_FLOAT_EQ(f(3, 0), 1.0f);
  EXPECT_FLOAT_EQ(f(4, 0), 1.0f);
  Field c(3, 3, 4.0f);
  rescale_to_unit(c, {4.0f, 4.0f});  // degenerate range: mid-grey
  EXPECT_FLOAT_EQ(c(1, 1), 0.5f);
}

TEST(NormaliseHeights, FrameMeanRemovedExactly) {
  auto clip = random_clip(64, 48, 1, 3);
  Field f = clip[0];
  const double m = mean(f);
  ASSERT_GT(std::abs(m), 1.0);
  remove_frame_mean(f);
  EXPECT_NEAR(mean(f), 0.0, 1e-5);
  EXPECT_NEAR(f(10, 10), clip[0](10, 10) - m, 1e-4);  // a shift, nothing else
}

TEST(NormaliseHeights, TemporalMeanRemovedExactlyPerPixel) {
  auto clip = random_clip(31, 17, 9, 5);
  const auto orig = clip;
  remove_temporal_mean(clip);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 31; ++x) {
      double s = 0, so = 0;
      for (std::size_t t = 0; t < clip.size(); ++t) s += clip[t](x, y), so += orig[t](x, y);
      ASSERT_NEAR(s / 9, 0.0, 1e-5) << x << "," << y;
      ASSERT_NEAR(clip[4](x, y), orig[4](x, y) - so / 9, 1e-4);
    }
  std::vector<Field> bad = {Field(3, 3), Field(3, 4)};
  EXPECT_THROW(remove_temporal_mean(bad), Error);
}

TEST(NormaliseHeights, RobustRangeOnAFullClip) {
  // 250 frames of 352×288 (the boiling-pot clip's size). The time is printed, not asserted
  // (speed belongs to bench/; under the sanitizers it is 3x slower).
  const auto clip = random_clip(352, 288, 250, 11);
  const auto t0 = std::chrono::steady_clock::now();
  const HeightRange r = robust_range(clip);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("robust_range over 250x352x288 values: %.3f s\n", s);
  // N(3, 20): the 0.5th/99.5th percentiles are 3 ∓ 2.5758·20.
  EXPECT_NEAR(r.lo, 3 - 2.5758 * 20, 0.2);
  EXPECT_NEAR(r.hi, 3 + 2.5758 * 20, 0.2);
}

}  // namespace
}  // namespace wc
