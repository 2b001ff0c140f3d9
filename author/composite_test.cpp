// Compositing (eq. 4.6 and the additive hot-springs mode): the square gradient's exact
// values, exact sums for the additive mode, and on real water the placed patch blending into
// the base with its spread kept.
#include "author/composite.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "author/crop.h"
#include "author/test_water.h"

namespace wc {
namespace {

using test::error_of;

TEST(Composite, SquareGradientIsEquation46) {
  const Field a = square_gradient(11, 11, 0.5, 0.5);
  EXPECT_FLOAT_EQ(a(5, 5), 1.0f);
  for (int i = 0; i < 11; ++i) {
    EXPECT_FLOAT_EQ(a(0, i), 0.0f);
    EXPECT_FLOAT_EQ(a(10, i), 0.0f);
    EXPECT_FLOAT_EQ(a(i, 0), 0.0f);
    EXPECT_FLOAT_EQ(a(i, 10), 0.0f);
  }
  EXPECT_FLOAT_EQ(a(8, 5), 0.4f);  // |p - e| / |c - e| = 2/5 along the ray
  EXPECT_FLOAT_EQ(a(7, 8), 0.4f);  // the ray leaves through y: 1 - 3/5
  EXPECT_FLOAT_EQ(a(3, 4), 0.6f);
  // An off-centre centre: c at x = 2 of 0..8; the ray to the left is 2 px, to the right 6.
  const Field b = square_gradient(9, 9, 0.25, 0.5);
  EXPECT_FLOAT_EQ(b(2, 4), 1.0f);
  EXPECT_FLOAT_EQ(b(1, 4), 0.5f);
  EXPECT_FLOAT_EQ(b(5, 4), 0.5f);
  EXPECT_FLOAT_EQ(b(8, 4), 0.0f);
}

TEST(Composite, AdditiveAdds) {
  auto base = test::synthetic_patch(
      12, 10, 3, 25, [](int c, int x, int y, int t) { return c == 4 ? 0.6 : x + 20.0 * y + t; });
  auto inner = test::synthetic_patch(4, 3, 3, 25, [](int c, int x, int y, int t) {
    return c == 4 ? 0.7 : 0.5 * x - y + 10.0 * t;
  });
  auto o = make_composite(base, inner, 5, 6, CompositeMode::Additive, 0.5, 0.5, 2.0);
  ASSERT_EQ(o->width(), 12);
  ASSERT_EQ(o->height(), 10);
  for (int t = 1; t <= 3; ++t) {
    const PatchFrame f = o->frame(t);
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) {
          const bool in = x >= 5 && x < 9 && y >= 6 && y < 9;
          const double b = c == 4 ? 0.6 : x + 20.0 * y + t;
          const double i = c == 4 ? 0.7 : 0.5 * (x - 5) - (y - 6) + 10.0 * t;
          double expect = in ? b + 2.0 * i : b;
          if (c == 4) expect = std::min(expect, 1.0);  // foam stays an opacity
          ASSERT_FLOAT_EQ(channel(f, c)(x, y), float(expect)) << c << " " << x << "," << y;
        }
  }
}

TEST(Composite, GradientBlendsRealWaterIn) {
  auto base = test::pot_patch(70, 90, 160, 110);
  // The lake, 99 x 99 (its centre a pixel), at the pot's 25 fps.
  auto lake = make_crop(test::lake_patch(60), 0, 0, 99, 99);
  std::vector<PatchFrame> frames;
  for (int t = 1; t <= 60; ++t) frames.push_back(lake->frame(t));
  PatchSourcePtr inner = std::make_shared<MemoryPatchSource>(std::move(frames), 25.0);
  const int x0 = 30, y0 = 5;
  auto o = make_composite(base, inner, x0, y0, CompositeMode::Gradient);
  auto lin_check = [&](int t) {
    const PatchFrame f = o->frame(t), b = base->frame(t), i = inner->frame(t);
    // Outside the footprint and on its border: the base; at the centre: the placed patch.
    EXPECT_EQ(f.height(10, 50), b.height(10, 50));
    EXPECT_EQ(f.height(x0 + 98, y0 + 40), b.height(x0 + 98, y0 + 40));
    EXPECT_EQ(f.height(x0 + 20, y0), b.height(x0 + 20, y0));
    EXPECT_EQ(f.height(x0 + 49, y0 + 49), i.height(49, 49));
  };
  lin_check(1);
  lin_check(33);
  // Halfway out from the centre the temporal spread is the target (eq. 4.3).
  const Field alpha = square_gradient(99, 99, 0.5, 0.5);
  double ratio = 0;
  int n = 0;
  for (int y = 20; y < 80; ++y)
    for (int x = 20; x < 80; ++x)
      if (std::abs(alpha(x, y) - 0.5f) < 0.02f) {
        const double a = alpha(x, y);
        const double target = (1 - a) * base->stats().stddev.height(x0 + x, y0 + y) +
                              a * inner->stats().stddev.height(x, y);
        ratio += o->stats().stddev.height(x0 + x, y0 + y) / target;
        ++n;
      }
  ASSERT_GT(n, 20);
  std::printf("[ measure  ] composite, pixels at alpha = 1/2: sigma/target %.3f (%d px)\n",
              ratio / n, n);
  EXPECT_NEAR(ratio / n, 1.0, 0.05);
}

TEST(Composite, UsesTheShorterFrameCount) {
  auto base = test::synthetic_patch(8, 8, 10, 25, [](int, int, int, int t) { return t; });
  auto inner = test::synthetic_patch(4, 4, 6, 25, [](int, int, int, int t) { return -t; });
  EXPECT_EQ(make_composite(base, inner, 2, 2, CompositeMode::Additive)->frames(), 6);
}

TEST(Composite, RejectsBadPlacements) {
  auto base = test::synthetic_patch(20, 10, 2, 25, [](int, int, int, int) { return 0; });
  auto inner = test::synthetic_patch(8, 6, 2, 25, [](int, int, int, int) { return 0; });
  auto slow = test::synthetic_patch(8, 6, 2, 10, [](int, int, int, int) { return 0; });
  EXPECT_EQ(error_of([&] { make_composite(base, inner, 15, 0, CompositeMode::Gradient); }),
            "composite: the placed patch (8x6 at 15,0) does not lie inside the base (20x10 px)");
  EXPECT_EQ(error_of([&] { make_composite(base, slow, 0, 0, CompositeMode::Gradient); }),
            "patches differ in fps: 25 vs 10");
  EXPECT_EQ(error_of([&] { make_composite(base, inner, 0, 0, CompositeMode::Gradient, 1.0); }),
            "composite centre 1,0.5 must lie inside the placed patch (fractions in (0, 1))");
  EXPECT_EQ(error_of([&] { make_composite(base, inner, 0, 0, CompositeMode::Additive, 1.0); }),
            "");  // the centre is not used when adding
}

}  // namespace
}  // namespace wc
