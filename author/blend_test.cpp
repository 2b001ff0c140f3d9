// Blending (thesis eqs. 4.1-4.5): exact values on synthetic patches, and on real water the
// damping a linear blend causes at the overlap's centre (figures 4.2-4.3), removed by the
// correction, with no seam at the overlap's borders.
#include "author/blend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "author/crop.h"
#include "author/cyclic_shift.h"
#include "author/extend.h"
#include "author/test_water.h"
#include "tests/support/tolerances.h"

namespace wc {
namespace {

using test::error_of;
using test_support::kDampingCorrectionSlack;

// Worst |sigma_out / target - 1| over every pixel of the overlap of a corrected blend of a and
// b (eq. 4.3: target = (1-alpha) sigma_A + alpha sigma_B, alpha = i/N across the overlap),
// and worst |mu_out - mu_target| / target (eq. 4.5 keeps the linear blend's mean), from
// independent statistics passes over the three sources.
struct OverlapError {
  double sigma = 0, mean = 0;
};
OverlapError corrected_overlap_error(const PatchSource& out, const PatchSource& a,
                                     const PatchSource& b, BlendAxis axis, int N) {
  const bool x = axis == BlendAxis::X;
  const auto &so = out.stats().stddev.height, &mo = out.stats().mean.height;
  const auto &sa = a.stats().stddev.height, &ma = a.stats().mean.height;
  const auto &sb = b.stats().stddev.height, &mb = b.stats().mean.height;
  const int across = x ? out.height() : out.width(), lead = (x ? a.width() : a.height()) - N;
  OverlapError e;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < across; ++j) {
      const double al = double(i) / N;
      const int xo = x ? lead + i : j, yo = x ? j : lead + i;
      const int xa = xo, ya = yo, xb = x ? i : j, yb = x ? j : i;
      const double target = (1 - al) * sa(xa, ya) + al * sb(xb, yb);
      const double mean = (1 - al) * ma(xa, ya) + al * mb(xb, yb);
      e.sigma = std::max(e.sigma, std::abs(so(xo, yo) / target - 1));
      e.mean = std::max(e.mean, std::abs(mo(xo, yo) - mean) / target);
    }
  return e;
}

// Mean over the rows of the temporal standard deviation of column x, divided by the target
// (1-alpha) sigma_A + alpha sigma_B of eq. 4.3, from independent stats passes.
double sigma_ratio(const PatchSource& out, const PatchSource& a, const PatchSource& b, int xo,
                   int xa, int xb, double alpha) {
  const auto& so = out.stats().stddev.height;
  const auto& sa = a.stats().stddev.height;
  const auto& sb = b.stats().stddev.height;
  double r = 0;
  for (int y = 0; y < out.height(); ++y)
    r += so(xo, y) / ((1 - alpha) * sa(xa, y) + alpha * sb(xb, y));
  return r / out.height();
}

TEST(Blend, LinearBlendIsEquation41) {
  // A = 1 + x, B = 10 - y: overlap N = 4, alpha = x/N across it.
  auto a = test::synthetic_patch(8, 3, 2, 25, [](int, int x, int, int t) { return 1 + x + t; });
  auto b = test::synthetic_patch(6, 3, 2, 25, [](int, int, int y, int t) { return 10 - y + t; });
  auto o = make_blend(a, b, BlendAxis::X, 4, false);
  ASSERT_EQ(o->width(), 8 + 6 - 4);
  ASSERT_EQ(o->height(), 3);
  ASSERT_EQ(o->frames(), 2);
  const PatchFrame f = o->frame(2);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) EXPECT_FLOAT_EQ(f.height(x, y), 1 + x + 2);
    for (int x = 0; x < 4; ++x) {
      const float al = x / 4.0f;
      EXPECT_NEAR(f.sfs(4 + x, y), (1 - al) * (1 + 4 + x + 2) + al * (10 - y + 2), 1e-5);
    }
    for (int x = 8; x < 10; ++x) EXPECT_FLOAT_EQ(f.u(x, y), 10 - y + 2);
  }
}

TEST(Blend, YAxisStacksRows) {
  auto a = test::synthetic_patch(3, 5, 1, 25, [](int, int, int y, int) { return y; });
  auto b = test::synthetic_patch(3, 4, 1, 25, [](int, int, int y, int) { return 100 + y; });
  auto o = make_blend(a, b, BlendAxis::Y, 2, false);
  ASSERT_EQ(o->width(), 3);
  ASSERT_EQ(o->height(), 5 + 4 - 2);
  const PatchFrame f = o->frame(1);
  EXPECT_FLOAT_EQ(f.height(1, 2), 2);
  EXPECT_FLOAT_EQ(f.height(1, 3), 3);                      // alpha = 0
  EXPECT_FLOAT_EQ(f.height(1, 4), 0.5f * 4 + 0.5f * 101);  // alpha = 1/2
  EXPECT_FLOAT_EQ(f.height(1, 6), 103);                    // B's row 3
}

TEST(Blend, CorrectionRestoresAnalyticSigma) {
  // Two uncorrelated unit sinusoids in time: the plain average at alpha = 1/2 has sigma
  // sqrt(1/2) of the target; corrected it is the target, and the mean is kept.
  const int T = 40;
  auto a = test::synthetic_patch(
      4, 2, T, 25, [](int, int, int, int t) { return 3 + std::sin(2 * M_PI * 3 * t / T); });
  auto b = test::synthetic_patch(
      4, 2, T, 25, [](int, int, int, int t) { return 3 + std::cos(2 * M_PI * 5 * t / T); });
  auto lin = make_blend(a, b, BlendAxis::X, 4, false);
  auto cor = make_blend(a, b, BlendAxis::X, 4, true);
  // Output column 2 is overlap column 2: alpha = 1/2; sigma of each input is sqrt(1/2).
  EXPECT_NEAR(lin->stats().stddev.height(2, 0), 0.5, 1e-4);
  EXPECT_NEAR(cor->stats().stddev.height(2, 0), std::sqrt(0.5), 1e-4);
  EXPECT_NEAR(cor->stats().mean.height(2, 0), 3.0, 1e-4);
  EXPECT_NEAR(cor->stats().stddev.height(0, 0), std::sqrt(0.5), 1e-4);  // alpha = 0: A itself
}

TEST(Blend, CorrectionRemovesDampingOnRealWater) {
  // Two crops of the boiling pot, side by side; 40 px overlap, 60 frames.
  auto a = test::pot_patch(70, 90, 120, 96);
  auto b = test::pot_patch(160, 90, 120, 96);
  const int N = 40, xo = 120 - N + N / 2;  // the overlap's centre column, alpha = 1/2
  auto lin = make_blend(a, b, BlendAxis::X, N, false);
  auto cor = make_blend(a, b, BlendAxis::X, N, true);
  const double rl = sigma_ratio(*lin, *a, *b, xo, 120 - N / 2, N / 2, 0.5);
  const double rc = sigma_ratio(*cor, *a, *b, xo, 120 - N / 2, N / 2, 0.5);
  std::printf(
      "[ measure  ] real water, x blend, overlap centre: sigma/target linear %.3f, "
      "corrected %.3f\n",
      rl, rc);
  EXPECT_NEAR(rc, 1.0, kDampingCorrectionSlack);
  EXPECT_LT(rl, 0.9);  // measurably damped
  // Every pixel of the overlap, every alpha, not just on average.
  const OverlapError e = corrected_overlap_error(*cor, *a, *b, BlendAxis::X, N);
  const OverlapError el = corrected_overlap_error(*lin, *a, *b, BlendAxis::X, N);
  std::printf(
      "[ measure  ] every overlap pixel: worst |sigma/target - 1| corrected %.2g (linear %.3f), "
      "worst mean error %.2g sigma\n",
      e.sigma, el.sigma, e.mean);
  EXPECT_LE(e.sigma, kDampingCorrectionSlack);
  EXPECT_LE(e.mean, kDampingCorrectionSlack);
  EXPECT_GT(el.sigma, 0.1);  // the measure sees the damping
}

TEST(Blend, TilingWaterWithItselfOffsetInTime) {
  // A with A started 30 frames later (a looped copy), blended in y: the thesis's tiling.
  auto src = test::pot_patch(70, 90, 128, 80);
  auto a = make_cyclic_shift(src, 1), b = make_cyclic_shift(src, 31);
  const int N = 32, yo = 80 - N + N / 2;
  auto lin = make_blend(a, b, BlendAxis::Y, N, false);
  auto cor = make_blend(a, b, BlendAxis::Y, N, true);
  double rl = 0, rc = 0;
  for (int x = 0; x < 128; ++x) {
    const double target = 0.5 * src->stats().stddev.height(x, 80 - N / 2) +
                          0.5 * src->stats().stddev.height(x, N / 2);
    rl += lin->stats().stddev.height(x, yo) / target / 128;
    rc += cor->stats().stddev.height(x, yo) / target / 128;
  }
  std::printf(
      "[ measure  ] real water tiled with itself (30 frames apart), y blend centre: "
      "sigma/target linear %.3f, corrected %.3f\n",
      rl, rc);
  EXPECT_NEAR(rc, 1.0, kDampingCorrectionSlack);
  EXPECT_LT(rl, 0.9);
  // Every pixel of the y overlap (every row, every alpha).
  const OverlapError e = corrected_overlap_error(*cor, *a, *b, BlendAxis::Y, N);
  std::printf("[ measure  ] every y-overlap pixel: worst |sigma/target - 1| %.2g, mean %.2g\n",
              e.sigma, e.mean);
  EXPECT_LE(e.sigma, kDampingCorrectionSlack);
  EXPECT_LE(e.mean, kDampingCorrectionSlack);
}

// Column profile of a field: p(x) = mean over the rows of F(x, y).
std::vector<double> column_mean(const Field& f) {
  std::vector<double> p(std::size_t(f.width()), 0.0);
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) p[x] += f(x, y) / f.height();
  return p;
}

struct SeamMeasure {
  double mean_step_border, mean_step_inside;  // steps of the temporal mean of sfs
  double grad_border, grad_inside;            // column-mean |dh/dx|
};

// Measures across the borders of the overlap (columns wa-N and wa of the output) against the
// columns of A and B outside it.
SeamMeasure seam(const PatchSource& o, int wa, int N) {
  Field grad(o.width() - 1, o.height());
  for (int t = 1; t <= o.frames(); ++t) {
    const PatchFrame f = o.frame(t);
    for (int y = 0; y < o.height(); ++y)
      for (int x = 0; x + 1 < o.width(); ++x)
        grad(x, y) += std::abs(f.height(x + 1, y) - f.height(x, y)) / o.frames();
  }
  const Field& mu = o.stats().mean.sfs;
  Field step(o.width() - 1, o.height());
  for (int y = 0; y < o.height(); ++y)
    for (int x = 0; x + 1 < o.width(); ++x) step(x, y) = std::abs(mu(x + 1, y) - mu(x, y));
  const auto g = column_mean(grad), d = column_mean(step);
  SeamMeasure m{0, 0, 0, 0};
  for (int x = 0; x < int(g.size()); ++x) {
    const bool border = x == wa - N - 1 || x == wa - N || x == wa - 1 || x == wa;
    const bool inside = x < wa - N - 1 || x > wa;
    if (border) {
      m.grad_border = std::max(m.grad_border, g[x]);
      m.mean_step_border = std::max(m.mean_step_border, d[x]);
    } else if (inside) {
      m.grad_inside = std::max(m.grad_inside, g[x]);
      m.mean_step_inside = std::max(m.mean_step_inside, d[x]);
    }
  }
  return m;
}

TEST(Blend, NoSeamAtTheOverlapBorders) {
  auto a = test::pot_patch(70, 90, 120, 96);
  auto b = test::pot_patch(160, 90, 120, 96);
  const int N = 40, wa = 120;
  const SeamMeasure m = seam(*make_blend(a, b, BlendAxis::X, N, true), wa, N);
  std::printf(
      "[ measure  ] overlap borders vs inside the patches: step of the temporal mean "
      "(sfs) %.4g vs %.4g, mean |dh/dx| %.4g vs %.4g\n",
      m.mean_step_border, m.mean_step_inside, m.grad_border, m.grad_inside);
  EXPECT_LE(m.mean_step_border, m.mean_step_inside);
  EXPECT_LE(m.grad_border, m.grad_inside);
  // The measure sees a seam: butting the patches together (a 1 px overlap) makes one.
  const SeamMeasure cut = seam(*make_blend(a, b, BlendAxis::X, 1, true), wa, 1);
  std::printf("[ measure  ] butted without a blend: mean |dh/dx| at the join %.4g vs %.4g\n",
              cut.grad_border, cut.grad_inside);
  EXPECT_GT(cut.grad_border, 2 * cut.grad_inside);
}

TEST(Blend, FoamStaysAnOpacity) {
  auto a = test::pot_patch(70, 90, 120, 96);
  auto b = test::pot_patch(160, 90, 120, 96);
  auto o = make_blend(a, b, BlendAxis::X, 40, true);
  for (int t : {1, 30, 60}) {
    const PatchFrame f = o->frame(t);
    for (std::size_t i = 0; i < f.foam.size(); ++i) {
      ASSERT_GE(f.foam.data()[i], 0.0f);
      ASSERT_LE(f.foam.data()[i], 1.0f);
    }
  }
}

TEST(Blend, UsesTheShorterFrameCount) {
  auto a = test::pot_patch(70, 90, 60, 40, 1, 50);
  auto b = test::pot_patch(70, 90, 60, 40, 1, 30);
  auto o = make_blend(a, b, BlendAxis::X, 10);
  EXPECT_EQ(o->frames(), 30);
  EXPECT_TRUE(test::same_bits(
      make_blend(make_crop(a, 0, 0, 60, 40, 1, 30), b, BlendAxis::X, 10)->frame(30), o->frame(30)));
}

TEST(Blend, FrameIntoMatchesFrameAndReusesStorage) {
  auto a = test::pot_patch(70, 90, 64, 48, 1, 20);
  auto b = test::pot_patch(100, 90, 64, 48, 1, 20);
  auto o = make_blend(a, b, BlendAxis::Y, 16);
  PatchFrame f;
  o->frame_into(5, f);
  const float* storage = f.height.data();
  o->frame_into(7, f);
  EXPECT_EQ(f.height.data(), storage);
  EXPECT_TRUE(test::same_bits(f, o->frame(7)));
}

TEST(Blend, RejectsBadArguments) {
  auto a = test::synthetic_patch(352, 288, 1, 25, [](int, int, int, int) { return 0; });
  auto b = test::synthetic_patch(352, 240, 1, 25, [](int, int, int, int) { return 0; });
  auto c = test::synthetic_patch(100, 288, 1, 10, [](int, int, int, int) { return 0; });
  EXPECT_EQ(error_of([&] { make_blend(a, a, BlendAxis::X, 400); }),
            "overlap 400 is wider than patch a (352 px)");
  EXPECT_EQ(error_of([&] { make_blend(a, c, BlendAxis::X, 200); }),
            "overlap 200 is wider than patch b (100 px)");
  EXPECT_EQ(error_of([&] { make_blend(a, a, BlendAxis::Y, 300); }),
            "overlap 300 is taller than patch a (288 px)");
  EXPECT_EQ(error_of([&] { make_blend(a, b, BlendAxis::X, 50); }),
            "patches differ in height for an x blend: 288 vs 240");
  EXPECT_EQ(error_of([&] { make_blend(a, c, BlendAxis::Y, 50); }),
            "patches differ in width for a y blend: 352 vs 100");
  EXPECT_EQ(error_of([&] { make_blend(a, c, BlendAxis::X, 50); }),
            "patches differ in fps: 25 vs 10");
  EXPECT_EQ(error_of([&] { make_blend(a, a, BlendAxis::X, 0); }),
            "overlap 0 must be at least 1 px");
}

}  // namespace
}  // namespace wc
