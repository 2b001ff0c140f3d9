// The cached temporal statistics of PatchSource (core/patch_source.h), which the damping
// correction and the renderer rely on: the batched streaming pass against a direct two-pass
// computation on real water, on sources computed by operations, and its cache.
#include <gtest/gtest.h>

#include <cmath>

#include "author/blend.h"
#include "author/crop.h"
#include "author/test_water.h"
#include "core/patch_source.h"

namespace wc {
namespace {

// Two-pass mean and population standard deviation of channel c at (x, y), in double.
std::pair<double, double> direct(const PatchSource& s, int c, int x, int y, int first, int last) {
  double m = 0;
  for (int t = first; t <= last; ++t) m += channel(s.frame(t), c)(x, y);
  m /= last - first + 1;
  double v = 0;
  for (int t = first; t <= last; ++t) {
    const double d = channel(s.frame(t), c)(x, y) - m;
    v += d * d;
  }
  return {m, std::sqrt(v / (last - first + 1))};
}

TEST(PatchStats, MatchesTwoPassOnRealWater) {
  auto src = test::pot_patch(70, 90, 48, 40, 1, 60);
  const PatchStats& s = src->stats();
  for (int c = 0; c < kPatchChannels; ++c)
    for (auto [x, y] : {std::pair{0, 0}, {47, 39}, {20, 13}, {5, 30}}) {
      const auto [m, sd] = direct(*src, c, x, y, 1, 60);
      EXPECT_NEAR(channel(s.mean, c)(x, y), m, 1e-6) << c;
      EXPECT_NEAR(channel(s.stddev, c)(x, y), sd, 1e-6 + 1e-5 * sd) << c;
    }
}

TEST(PatchStats, LargeOffsetsDoNotCancel) {
  // Values 1000 + small variations: sums are shifted by the first frame, so the spread of
  // 0.01 survives in float output.
  auto src = test::synthetic_patch(3, 2, 50, 25, [](int c, int x, int, int t) {
    return 1000.0 + c + x + 0.01 * std::sin(0.7 * t);
  });
  const auto [m, sd] = direct(*src, 1, 2, 1, 1, 50);
  EXPECT_NEAR(src->stats().stddev.sfs(2, 1), sd, 1e-5);
  EXPECT_NEAR(src->stats().mean.sfs(2, 1), m, 1e-4);
}

TEST(PatchStats, SubrangesAndComputedSources) {
  auto src = test::pot_patch(70, 90, 48, 40, 1, 40);
  const PatchStats sub = compute_patch_stats(*src, 11, 30);
  const auto [m, sd] = direct(*src, 0, 7, 9, 11, 30);
  EXPECT_NEAR(sub.mean.height(7, 9), m, 1e-6);
  EXPECT_NEAR(sub.stddev.height(7, 9), sd, 1e-6);
  // A blend is evaluated frame by frame through frame_view / frame_into.
  auto b = make_blend(src, make_crop(src, 0, 0, 48, 40, 1, 40), BlendAxis::X, 12);
  const auto [bm, bsd] = direct(*b, 2, 40, 20, 1, 40);
  EXPECT_NEAR(b->stats().mean.u(40, 20), bm, 1e-6);
  EXPECT_NEAR(b->stats().stddev.u(40, 20), bsd, 1e-5);
  EXPECT_THROW(compute_patch_stats(*src, 0, 10), Error);
  EXPECT_THROW(compute_patch_stats(*src, 5, 41), Error);
}

TEST(PatchStats, ComputedOnceAndCached) {
  auto src = test::pot_patch(70, 90, 48, 40, 1, 20);
  const PatchStats* first = &src->stats();
  EXPECT_EQ(first, &src->stats());
}

TEST(PatchStats, BatchesStayWithinMemory) {
  // Frames held in memory come by reference, 16 at a time; computed frames stop the batch at
  // the budget.
  auto held = test::synthetic_patch(64, 64, 40, 25, [](int, int x, int, int t) { return x + t; });
  auto computed = make_crop(held, 0, 0, 60, 60);
  FrameBatch a({held.get()});
  EXPECT_EQ(a.fill(1, 40), 16);
  EXPECT_EQ(a.fill(33, 40), 8);
  EXPECT_EQ(a.at(0, 7).height(3, 0), 3 + 40);
  const std::size_t frame_bytes = 60 * 60 * kPatchChannels * sizeof(float);
  FrameBatch b({held.get(), computed.get()}, 3 * frame_bytes);
  EXPECT_EQ(b.fill(1, 40), 3);
  EXPECT_EQ(b.at(1, 2).height(5, 5), 5 + 3);
  EXPECT_EQ(b.at(0, 2).height(5, 5), 5 + 3);
}

TEST(PatchStats, FramePoolReusesFrames) {
  FramePool pool;
  const float* storage = nullptr;
  {
    auto a = pool.acquire();
    resize_frame(*a, 30, 20);
    storage = a->height.data();
  }
  auto b = pool.acquire();
  EXPECT_EQ(b->width(), 30);
  EXPECT_EQ(b->height.data(), storage);
  auto c = pool.acquire();  // a second, fresh frame while b is held
  EXPECT_EQ(c->width(), 0);
}

}  // namespace
}  // namespace wc
