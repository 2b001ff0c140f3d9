// Stretching: a patch linear in x, y and t stays exactly linear, with the end samples in place;
// velocities scale with the stretch.
#include "author/stretch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "author/test_water.h"

namespace wc {
namespace {

using test::error_of;

// height = x + 10 y + 100 t, sfs = x, u = v = 1, foam = 0.5.
PatchSourcePtr ramp(int w, int h, int frames) {
  return test::synthetic_patch(w, h, frames, 25, [](int c, int x, int y, int t) -> double {
    switch (c) {
      case 0:
        return x + 10.0 * y + 100.0 * t;
      case 1:
        return x;
      case 4:
        return 0.5;
      default:
        return 1.0;
    }
  });
}

TEST(Stretch, RampStaysARamp) {
  auto s = make_stretch(ramp(11, 6, 5), 2.0, 1.5, 3.0);
  ASSERT_EQ(s->width(), 22);
  ASSERT_EQ(s->height(), 9);
  ASSERT_EQ(s->frames(), 15);
  // Output index i samples source coordinate i (n-1)/(n'-1).
  const double kx = 10.0 / 21, ky = 5.0 / 8, kt = 4.0 / 14;
  for (int t = 1; t <= 15; ++t) {
    const PatchFrame f = s->frame(t);
    for (int y = 0; y < 9; ++y)
      for (int x = 0; x < 22; ++x) {
        const double expect = x * kx + 10 * (y * ky) + 100 * (1 + (t - 1) * kt);
        ASSERT_NEAR(f.height(x, y), expect, 2e-3) << x << "," << y << "," << t;
        ASSERT_NEAR(f.sfs(x, y), x * kx, 1e-5);
        ASSERT_NEAR(f.foam(x, y), 0.5, 1e-6);
      }
  }
  // The end samples are the source's end samples.
  EXPECT_FLOAT_EQ(s->frame(15).height(21, 8), 10 + 50 + 500);
  EXPECT_FLOAT_EQ(s->frame(1).height(0, 0), 100);
}

TEST(Stretch, VelocitiesScaleWithTheStretch) {
  auto s = make_stretch(ramp(11, 6, 5), 2.0, 1.5, 3.0);
  const PatchFrame f = s->frame(7);
  // As applied: x by 21/10, y by 8/5, time by 14/4.
  EXPECT_NEAR(f.u(3, 3), (21.0 / 10) / (14.0 / 4), 1e-6);
  EXPECT_NEAR(f.v(3, 3), (8.0 / 5) / (14.0 / 4), 1e-6);
  // Large patches: the factor as applied is the one asked for, to the rounding of the size.
  auto big = make_stretch(ramp(352, 2, 2), 2.0, 1.0, 1.0);
  EXPECT_NEAR(big->frame(1).u(100, 0), 2.0, 0.005);
  EXPECT_FLOAT_EQ(big->frame(1).v(100, 0), 1.0f);
}

TEST(Stretch, IdentityIsExact) {
  auto src = test::pot_patch(70, 90, 40, 30, 1, 10);
  auto s = make_stretch(src, 1, 1, 1);
  for (int t : {1, 5, 10}) EXPECT_TRUE(test::same_bits(s->frame(t), src->frame(t)));
}

TEST(Stretch, ShrinkingKeepsRealWaterSmooth) {
  auto src = test::pot_patch(70, 90, 120, 96, 1, 20);
  auto s = make_stretch(src, 0.5, 0.5, 0.5);
  ASSERT_EQ(s->width(), 60);
  ASSERT_EQ(s->height(), 48);
  ASSERT_EQ(s->frames(), 10);
  // A sample that falls on a source pixel and frame is that pixel: output x = 0 on x = 0,
  // output frame 10 on source frame 20.
  EXPECT_FLOAT_EQ(s->frame(10).height(0, 0), src->frame(20).height(0, 0));
  // Smoothness: the Laplacian energy E = mean (5-point Laplacian)^2. On the output grid the
  // stencil spans kx, ky source pixels (the sample spacing, 119/59 and 95/47), so a smooth
  // resampling has the energy of that wider stencil applied to the source itself, E_k (bilinear
  // samples at x +- kx, y +- ky of every source pixel); the bilinear weights (a convex
  // combination) and the linear blend of frames only lower it. Steps or jaggies from a wrong
  // sample position or weight add energy above E_k. Measured over all frames; the bound allows
  // 5 % for the output sampling fewer, other positions than E_k's every pixel.
  const auto energy = [](const PatchSource& p, double kx, double ky) {
    double e = 0;
    long n = 0;
    for (int t = 1; t <= p.frames(); ++t) {
      const Field& h = p.frame(t).height;
      for (int y = int(std::ceil(ky)); y + ky < h.height() - 1; ++y)
        for (int x = int(std::ceil(kx)); x + kx < h.width() - 1; ++x, ++n) {
          const float fx = float(x), fy = float(y), ax = float(kx), ay = float(ky);
          const double l = h.sample(fx - ax, fy) + h.sample(fx + ax, fy) + h.sample(fx, fy - ay) +
                           h.sample(fx, fy + ay) - 4.0 * h(x, y);
          e += l * l;
        }
    }
    return e / double(n);
  };
  const double kx = 119.0 / 59, ky = 95.0 / 47, ek = energy(*src, kx, ky);
  const double ratio = energy(*s, 1, 1) / ek;
  std::printf("[ measure  ] Laplacian energy out / source's at the output spacing: %.3f\n", ratio);
  EXPECT_LE(ratio, 1.05);
  // The measure sees roughness: shrunk in space only (frames stay the source's), the bound
  // holds, and the same output with every other column sampled one source pixel off (a
  // sample-position error) breaks it.
  auto space = make_stretch(src, 0.5, 0.5, 1.0);
  const double space_ratio = energy(*space, 1, 1) / ek;
  EXPECT_LE(space_ratio, 1.05);
  std::vector<PatchFrame> jagged;
  for (int t = 1; t <= space->frames(); ++t) {
    PatchFrame f = space->frame(t);
    const Field& g = src->frame(t).height;
    for (int y = 0; y < f.rows(); ++y)
      for (int x = 1; x < f.width(); x += 2)
        f.height(x, y) = g.sample(float(x * kx + 1), float(y * ky));
    jagged.push_back(std::move(f));
  }
  const double jag = energy(MemoryPatchSource(std::move(jagged), 25.0), 1, 1) / ek;
  std::printf("[ measure  ] space only %.3f; every other column off by 1 px: %.3f\n", space_ratio,
              jag);
  EXPECT_GT(jag, 1.05);
}

TEST(Stretch, RejectsBadFactors) {
  auto src = ramp(10, 10, 10);
  EXPECT_EQ(error_of([&] { make_stretch(src, 0, 1, 1); }), "stretch x factor 0 must be positive");
  EXPECT_EQ(error_of([&] { make_stretch(src, 1, -2, 1); }), "stretch y factor -2 must be positive");
  EXPECT_EQ(error_of([&] { make_stretch(src, 1, 1, 0.01); }),
            "stretch time factor 0.01 leaves 0 frames of 10");
  EXPECT_EQ(error_of([&] { make_stretch(src, 1e4, 1, 1); }),
            "stretch x factor 10000 makes 100000 px, more than 32768");
}

}  // namespace
}  // namespace wc
