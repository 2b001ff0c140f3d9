// Compositing (eq. 4.6 and the additive hot-springs mode): the square gradient's exact
// values, exact sums for the additive mode, and on real water the placed patch blending into
// the base with its spread kept.
#include "author/composite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "author/crop.h"
#include "author/extend.h"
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
  // 5x5 placed at (5, 4), centre pixel (2, 2): weights 0 on the border, 1/2 on the ring
  // inside it, 1 at the centre (eq. 4.6); with blend 0.5 the inner ring is already 1.
  auto inner5 = test::synthetic_patch(5, 5, 3, 25, [](int c, int x, int y, int t) {
    return c == 4 ? 0.7 : 0.5 * x - y + 10.0 * t;
  });
  for (double blend : {1.0, 0.5}) {
    auto o = make_composite(base, inner5, 5, 4, CompositeMode::Additive, 0.5, 0.5, 2.0, blend);
    ASSERT_EQ(o->width(), 12);
    ASSERT_EQ(o->height(), 10);
    for (int t = 1; t <= 3; ++t) {
      const PatchFrame f = o->frame(t);
      for (int c = 0; c < kPatchChannels; ++c)
        for (int y = 0; y < 10; ++y)
          for (int x = 0; x < 12; ++x) {
            const int ix = x - 5, iy = y - 4;
            const bool in = ix >= 0 && ix < 5 && iy >= 0 && iy < 5;
            const int ring = in ? std::max(std::abs(ix - 2), std::abs(iy - 2)) : 2;
            const double w = std::min(1.0, (1.0 - ring / 2.0) / blend);
            const double b = c == 4 ? 0.6 : x + 20.0 * y + t;
            const double i = c == 4 ? 0.7 : 0.5 * ix - iy + 10.0 * t;
            double expect = b + 2.0 * w * i;
            if (c == 4) expect = std::min(expect, 1.0);  // foam stays an opacity
            ASSERT_NEAR(channel(f, c)(x, y), float(expect), 1e-5) << c << " " << x << "," << y;
          }
    }
  }
}

TEST(Composite, AdditiveWithoutFadeAtTheCentre) {
  auto base = test::synthetic_patch(
      12, 10, 3, 25, [](int c, int x, int y, int t) { return c == 4 ? 0.6 : x + 20.0 * y + t; });
  auto inner = test::synthetic_patch(4, 3, 3, 25, [](int c, int x, int y, int t) {
    return c == 4 ? 0.7 : 0.5 * x - y + 10.0 * t;
  });
  // A tiny blend width: every pixel but the border gets the full gain.
  auto o = make_composite(base, inner, 5, 6, CompositeMode::Additive, 0.5, 0.5, 2.0, 0.01);
  ASSERT_EQ(o->width(), 12);
  ASSERT_EQ(o->height(), 10);
  for (int t = 1; t <= 3; ++t) {
    const PatchFrame f = o->frame(t);
    for (int c = 0; c < kPatchChannels; ++c)
      for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) {
          const bool in = x > 5 && x < 8 && y == 7;  // inside the border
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
            "composite centre 1,0.5 must lie inside the placed patch (fractions in (0, 1))");
  EXPECT_EQ(
      error_of([&] { make_composite(base, inner, 0, 0, CompositeMode::Additive, 0.5, 0.5, 1, 0); }),
      "composite blend 0 must lie in (0, 1] (a fraction of the way from the border to the "
      "centre)");
}

// The hot springs (scenes/hot_springs.json): flowing water added (gain 0.6) onto the lake
// extended to 240 x 180. The height step across the footprint's border, over the median
// step of the whole frame: a weight that starts at 1 (a plain sum) leaves a visible square.
double border_step_ratio(const PatchSource& o, int x0, int y0, int w, int h) {
  double ratio = 0;
  for (int t = 1; t <= o.frames(); ++t) {
    const PatchFrame f = o.frame(t);
    const Field& z = f.height;
    std::vector<float> steps;
    for (int y = 0; y < z.height(); ++y)
      for (int x = 0; x + 1 < z.width(); ++x) steps.push_back(std::abs(z(x + 1, y) - z(x, y)));
    for (int y = 0; y + 1 < z.height(); ++y)
      for (int x = 0; x < z.width(); ++x) steps.push_back(std::abs(z(x, y + 1) - z(x, y)));
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    const double median = steps[steps.size() / 2];
    double border = 0;
    int n = 0;
    for (int y = y0; y < y0 + h; ++y) {  // left and right edges: outside -> first inside pixel
      border +=
          std::abs(z(x0 + 1, y) - z(x0 - 1, y)) / 2 + std::abs(z(x0 + w - 2, y) - z(x0 + w, y)) / 2;
      n += 2;
    }
    for (int x = x0; x < x0 + w; ++x) {
      border +=
          std::abs(z(x, y0 + 1) - z(x, y0 - 1)) / 2 + std::abs(z(x, y0 + h - 2) - z(x, y0 + h)) / 2;
      n += 2;
    }
    ratio += border / n / median;
  }
  return ratio / o.frames();
}

TEST(Composite, AdditiveFootprintHasNoEdge) {
  const int frames = 20;
  auto lake = test::lake_patch(frames);
  auto flowing =
      test::real_patch("video/flowing_water_100x100.mp4", 20, 20, 60, 60, 1, frames, 10.0);
  auto big = make_extend(lake, 240, 180, 30, 11);
  // The plain sum (what additive was): a step of the added patch's size at the border.
  auto plain = std::make_shared<MemoryPatchSource>(
      [&] {
        std::vector<PatchFrame> out;
        for (int t = 1; t <= big->frames(); ++t) {
          PatchFrame f = big->frame(t);
          const PatchFrame i = flowing->frame(t);
          for (int y = 0; y < 60; ++y)
            for (int x = 0; x < 60; ++x) f.height(40 + x, 30 + y) += 0.6f * i.height(x, y);
          out.push_back(std::move(f));
        }
        return out;
      }(),
      10.0);
  auto faded = make_composite(big, flowing, 40, 30, CompositeMode::Additive, 0.5, 0.5, 0.6);
  auto narrow = make_composite(big, flowing, 40, 30, CompositeMode::Additive, 0.5, 0.5, 0.6, 0.25);
  const double r_plain = border_step_ratio(*plain, 40, 30, 60, 60);
  const double r_base = border_step_ratio(*big, 40, 30, 60, 60);
  const double r_faded = border_step_ratio(*faded, 40, 30, 60, 60);
  const double r_narrow = border_step_ratio(*narrow, 40, 30, 60, 60);
  std::printf(
      "[ measure  ] hot springs additive: border step / median step: plain sum %.2f, faded "
      "(blend 1) %.2f, blend 0.25 %.2f, the base alone %.2f\n",
      r_plain, r_faded, r_narrow, r_base);
  EXPECT_GT(r_plain, 1.5);  // the measure sees the square
  EXPECT_LE(r_faded, 1.3);
  EXPECT_LE(r_narrow, 1.3);
}

}  // namespace
}  // namespace wc
