// Looping (Section 4.3): on real water the jump from the last frame back to the first is no
// larger than an ordinary frame-to-frame step; the blended frames keep their spatial spread.
#include "author/loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "author/crop.h"
#include "author/loop_profile.h"
#include "author/test_water.h"

namespace wc {
namespace {

using test::error_of;
using test::mean_abs_diff;

double spatial_sd(const Field& f) {
  double s = 0, ss = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    s += f.data()[i];
    ss += double(f.data()[i]) * f.data()[i];
  }
  const double m = s / f.size();
  return std::sqrt(std::max(0.0, ss / f.size() - m * m));
}

// Frame-to-frame mean |difference| of channel c through the loop and across its wrap, and the
// source's own last -> first jump, against the median step of the loop.
void check_wrap(const char* name, const PatchSourcePtr& src, int K, bool naive_jumps) {
  auto loop = make_loop(src, K);
  ASSERT_EQ(loop->frames(), src->frames() - K);
  std::vector<PatchFrame> f;
  for (int t = 1; t <= loop->frames(); ++t) f.push_back(loop->frame(t));
  for (int c : {0, 2}) {  // height and u
    std::vector<double> steps;
    for (std::size_t t = 0; t + 1 < f.size(); ++t)
      steps.push_back(mean_abs_diff(channel(f[t], c), channel(f[t + 1], c)));
    const double wrap = mean_abs_diff(channel(f.back(), c), channel(f.front(), c));
    const double naive =
        mean_abs_diff(channel(src->frame(src->frames()), c), channel(src->frame(1), c));
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    std::printf(
        "[ measure  ] %s, K = %d, %s: last->first step %.4g, median step %.4g (ratio "
        "%.2f); the source's own last->first %.4g (ratio %.2f)\n",
        name, K, c == 0 ? "height" : "u", wrap, median, wrap / median, naive, naive / median);
    EXPECT_LE(wrap, 1.5 * median);
    if (naive_jumps) {
      EXPECT_GT(naive, 1.5 * median);  // without the loop it jumps
    }
    // No step anywhere in the loop stands out either.
    EXPECT_LE(*std::max_element(steps.begin(), steps.end()), 3 * median);
  }
}

TEST(Loop, LastFrameRunsIntoTheFirst) {
  // The lake (10 fps) changes slowly, so cutting it without a loop is a visible jump; K = 10
  // frames is one second. The boiling pot (25 fps) changes so fast that even the uncut
  // source's last -> first step is near its ordinary steps.
  check_wrap("lake", test::lake_patch(60), 10, true);
  check_wrap("boiling pot", test::pot_patch(70, 90, 120, 96, 1, 60), 12, false);
}

TEST(Loop, PlainFramesPassThroughAndTheLastIsFrameK) {
  auto src = test::pot_patch(70, 90, 64, 48, 1, 40);
  const int K = 8;
  auto loop = make_loop(src, K);
  for (int t = 1; t <= 40 - 2 * K; ++t)
    ASSERT_TRUE(test::same_bits(loop->frame(t), src->frame(K + t))) << t;
  EXPECT_TRUE(test::same_bits(loop->frame(40 - K), src->frame(K)));
}

TEST(Loop, BlendedFramesKeepTheirSpatialSpread) {
  // Eqs. 4.3-4.5 over x and y at each of the seam's blends: sigma of a blended frame =
  // (1 - theta) sigma_A + theta sigma_B, theta the frame's place on the blend and A, B the end
  // and start blocks at the frame's times (author/loop_profile.h: at a fractional time
  // sigma_A = (1 - fa) sigma_{A_j} + fa sigma_{A_{j+1}}, likewise B). The lake's seam plays
  // its blocks slowed (fractional times), the pot's at their own speed.
  for (const bool lake : {false, true}) {
    auto src = lake ? test::lake_patch(60) : test::pot_patch(70, 90, 120, 96, 1, 60);
    const int K = lake ? 5 : 12;
    auto loop = make_loop(src, K);
    const LoopSeam seam = loop_seam(*src, K);
    ASSERT_EQ(seam.theta.size(), std::size_t(K) + 1);
    EXPECT_EQ(seam.theta.front(), 0.0);
    EXPECT_EQ(seam.theta.back(), 1.0);
    for (int i = 1; i <= K; ++i)
      EXPECT_GE(seam.theta[std::size_t(i)], seam.theta[std::size_t(i - 1)]) << i;
    std::printf("[ measure  ] %s seam K = %d: speed %.2f\n", lake ? "lake" : "pot", K, seam.speed);
    if (lake) {
      EXPECT_LT(seam.speed, 1.0);  // so the fractional times are tested
    }
    for (int i = 1; i < K; ++i) {
      const SeamPlace p = seam.place(i);
      const SeamFrames f = seam_frames(60, K, p);
      const PatchFrame o = loop->frame(60 - 2 * K + i);
      PatchFrame F[4];
      for (int n = 0; n < 4; ++n) F[n] = src->frame(f.frame[n]);
      for (int c = 0; c < 4; ++c) {
        const double sa =
            (1 - f.fa) * spatial_sd(channel(F[0], c)) + f.fa * spatial_sd(channel(F[1], c));
        const double sb =
            (1 - f.fb) * spatial_sd(channel(F[2], c)) + f.fb * spatial_sd(channel(F[3], c));
        const double target = (1 - p.theta) * sa + p.theta * sb;
        EXPECT_NEAR(spatial_sd(channel(o, c)) / target, 1.0, 1e-3) << "frame " << i << " ch " << c;
      }
    }
  }
}

// The steps through a loop's blended frames (the entry from the plain frames, every step
// between blended frames, and the wrap back to frame 1), mean |dh| over the median step of
// the source itself; `correct` false is a plain crossfade (1 - a) A + a B.
struct SeamSteps {
  double worst = 0, smallest = 1e30;
};
SeamSteps seam_steps(const PatchSourcePtr& src, int K, bool correct) {
  const int T = src->frames();
  std::vector<double> own;
  for (int t = 1; t < T; ++t)
    own.push_back(mean_abs_diff(src->frame(t).height, src->frame(t + 1).height));
  std::nth_element(own.begin(), own.begin() + own.size() / 2, own.end());
  const double median = own[own.size() / 2];
  auto loop = make_loop(src, K);
  auto out = [&](int t) {
    if (correct || t <= T - 2 * K) return loop->frame(t).height;
    const int i = t - (T - 2 * K);
    const double a = double(i) / K;
    Field h = src->frame(T - K + i).height;
    const Field b = src->frame(i).height;
    for (std::size_t k = 0; k < h.size(); ++k)
      h.data()[k] = float((1 - a) * h.data()[k] + a * b.data()[k]);
    return h;
  };
  SeamSteps s;
  Field prev = out(T - 2 * K);
  for (int t = T - 2 * K + 1; t <= T - K + 1; ++t) {
    const Field cur = out(t <= T - K ? t : 1);  // the last step is the wrap
    const double r = mean_abs_diff(prev, cur) / median;
    s.worst = std::max(s.worst, r);
    s.smallest = std::min(s.smallest, r);
    prev = cur;
  }
  return s;
}

TEST(Loop, BlendedTransitionsOverTheWholeClip) {
  // Not only the wrap (by construction a source step): every step through the blend, with the
  // loop over the whole clip (frames 1-60). The lake's frames 1 -> 2 are a skip (2.4x the
  // median step) that every such blend inherits; loops placed by the seam search
  // (loop_points_test.cpp) avoid it. The plain crossfade's steps are smaller where it damps
  // the waves (its frames lose spatial spread, Loop.BlendedFramesKeepTheirSpatialSpread).
  auto lake = test::lake_patch(60);
  for (int K : {4, 6, 8, 10, 12}) {
    const SeamSteps c = seam_steps(lake, K, true), x = seam_steps(lake, K, false);
    std::printf(
        "[ measure  ] lake loop over frames 1-60, K = %d: steps through the blend / median "
        "source step: corrected %.2f..%.2f, plain crossfade %.2f..%.2f\n",
        K, c.smallest, c.worst, x.smallest, x.worst);
    EXPECT_LE(c.worst, 2.5) << K;     // no worse than the clip's own skip
    EXPECT_GE(c.smallest, 0.8) << K;  // the corrected blend does not slow the water down
  }
}

// Every step through the seam of the loop over source frames a..b with overlap K: from the
// last plain frame through the K blended frames and the wrap to frame 1, mean |dh|; `correct`
// false is a plain crossfade (1 - alpha) A + alpha B of the same frames.
std::vector<double> seam_steps_of(const PatchSourcePtr& src, int a, int b, int K, bool correct) {
  LoopChoice c;
  c.start = a, c.length = b - a + 1, c.overlap = K;
  auto loop = make_chosen_loop(src, c);
  const int n = loop->frames(), L = c.length;
  auto out = [&](int t) {  // output frame t of the loop (1..n), or its crossfade
    if (correct || t <= n - K) return loop->frame(t).height;
    const int i = t - (n - K);
    const double alpha = double(i) / K;
    Field h = src->frame(a - 1 + L - K + i).height;
    const Field& B = src->frame(a - 1 + i).height;
    for (std::size_t k = 0; k < h.size(); ++k)
      h.data()[k] = float((1 - alpha) * h.data()[k] + alpha * B.data()[k]);
    return h;
  };
  std::vector<double> steps;
  Field prev = out(n - K);
  for (int t = n - K + 1; t <= n + 1; ++t) {
    const Field cur = out(t <= n ? t : 1);
    steps.push_back(mean_abs_diff(prev, cur));
    prev = cur;
  }
  return steps;
}

// The least spatial sigma of a seam's blended frames over the least spatial sigma of the frames
// of the two blocks it blends (A_0..A_K, B_1..B_K): whether the seam flattens the water below
// anything in the blocks; for the damping-corrected loop (`correct`) or a plain crossfade.
double least_spread(const PatchSourcePtr& src, int a, int b, int K, bool correct) {
  const int L = b - a + 1;
  LoopChoice c;
  c.start = a, c.length = L, c.overlap = K;
  auto loop = make_chosen_loop(src, c);
  double blocks = 1e30;
  for (int i = 0; i <= K; ++i)
    blocks = std::min(blocks, spatial_sd(src->frame(a - 1 + L - K + i).height));
  for (int i = 1; i <= K; ++i) blocks = std::min(blocks, spatial_sd(src->frame(a - 1 + i).height));
  double least = 1e30;
  for (int i = 1; i < K; ++i) {
    const double alpha = double(i) / K;
    Field h = src->frame(a - 1 + L - K + i).height;
    if (correct) {
      h = loop->frame(loop->frames() - K + i).height;
    } else {
      const Field B = src->frame(a - 1 + i).height;
      for (std::size_t k = 0; k < h.size(); ++k)
        h.data()[k] = float((1 - alpha) * h.data()[k] + alpha * B.data()[k]);
    }
    least = std::min(least, spatial_sd(h) / blocks);
  }
  return least;
}

double median_of(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// One clip's seams: its skipped steps (over 1.5x the median source step), then for each K the
// longest loop (at least 30 frames played) whose two blended windows (the source steps the
// seam is made of: B = a..a+K, A = b-K..b) hold no skip, and every step through its seam (not
// only the wrap) against the median source step, for the damping-corrected loop and a plain
// crossfade of the same frames. Returns the number of K measured.
struct SeamFigures {
  double worst = 0;        // largest step / median source step
  double worst_local = 0;  // the same over the median of the blended windows' own steps
  double departure = 0;    // largest |step / median - 1|: a jump or a slow-down
  double departure_crossfade = 0;
  double spread = 0, spread_crossfade = 0;  // least_spread
  double speed = 1;                         // of the blocks through the seam
};
int seam_figures(const char* name, const PatchSourcePtr& src, const std::vector<int>& Ks,
                 std::vector<SeamFigures>& out, int* skips_out) {
  const int T = src->frames();
  std::vector<double> own;  // own[t - 1]: the step t -> t + 1
  for (int t = 1; t < T; ++t)
    own.push_back(mean_abs_diff(src->frame(t).height, src->frame(t + 1).height));
  const double median = median_of(own);
  std::vector<bool> skip(own.size());
  int skips = 0;
  for (std::size_t k = 0; k < own.size(); ++k) skips += (skip[k] = own[k] > 1.5 * median);
  std::printf("[ measure  ] %s, %d frames: %d steps over 1.5x the median:", name, T, skips);
  for (std::size_t k = 0; k < own.size(); ++k)
    if (skip[k]) std::printf(" %zu->%zu (%.2f)", k + 1, k + 2, own[k] / median);
  std::printf("\n");
  *skips_out = skips;
  const auto clean = [&](int from, int to) {
    for (int t = from; t < to; ++t)
      if (skip[std::size_t(t - 1)]) return false;
    return true;
  };
  int measured = 0;
  for (int K : Ks) {
    int best_a = 0, best_b = 0;
    for (int a = 1; a <= T; ++a)
      for (int b = T; b >= a + 2 * K && b - a + 1 - K >= 30; --b)
        if (clean(a, a + K) && clean(b - K, b) && b - a > best_b - best_a) best_a = a, best_b = b;
    if (best_a == 0) {
      std::printf("[ measure  ] %s, K = %d: no loop with both windows free of skips\n", name, K);
      continue;
    }
    ++measured;
    std::vector<double> blended;
    for (int t = best_a; t < best_a + K; ++t) blended.push_back(own[std::size_t(t - 1)]);
    for (int t = best_b - K; t < best_b; ++t) blended.push_back(own[std::size_t(t - 1)]);
    const double local = median_of(blended);
    const std::vector<double> c = seam_steps_of(src, best_a, best_b, K, true),
                              x = seam_steps_of(src, best_a, best_b, K, false);
    SeamFigures f;
    double worst_x = 0, lo_c = 1e30, lo_x = 1e30;
    for (std::size_t k = 0; k < c.size(); ++k) {
      f.worst = std::max(f.worst, c[k] / median);
      f.worst_local = std::max(f.worst_local, c[k] / local);
      worst_x = std::max(worst_x, x[k] / median);
      lo_c = std::min(lo_c, c[k] / median), lo_x = std::min(lo_x, x[k] / median);
      f.departure = std::max(f.departure, std::abs(c[k] / median - 1));
      f.departure_crossfade = std::max(f.departure_crossfade, std::abs(x[k] / median - 1));
    }
    f.spread = least_spread(src, best_a, best_b, K, true);
    f.spread_crossfade = least_spread(src, best_a, best_b, K, false);
    f.speed =
        loop_seam(*make_crop(src, 0, 0, src->width(), src->height(), best_a, best_b - best_a + 1),
                  K)
            .speed;
    std::printf(
        "[ measure  ] %s loop over frames %d-%d, K = %d (speed %.2f): steps through the seam "
        "%.2f..%.2fx the median source step (worst %.2fx the blended windows' own median), "
        "spatial sigma down to %.3f of the blocks' least; plain crossfade %.2f..%.2fx (sigma down "
        "to %.2f); largest departure |r - 1| %.2f vs the crossfade's %.2f\n",
        name, best_a, best_b, K, f.speed, lo_c, f.worst, f.worst_local, f.spread, lo_x, worst_x,
        f.spread_crossfade, f.departure, f.departure_crossfade);
    out.push_back(f);
  }
  return measured;
}

TEST(Loop, BlendedTransitionsWithinOneAndAHalfSourceSteps) {
  // The boiling pot (25 fps) is a real clip whose frames follow one another without skips:
  // every step through the seam (entry, the K blended frames, the wrap) is within 1.5x its
  // median source step, measured also against the median of the very steps the seam blends,
  // for several K; and the seam departs less from an ordinary step than a plain crossfade of
  // the same frames, whose steps shrink as it damps the waves (the water slows and flattens
  // through it; Loop.BlendedFramesKeepTheirSpatialSpread).
  std::vector<SeamFigures> pot;
  int skips = 0;
  const int n = seam_figures("boiling pot", test::pot_patch(70, 90, 120, 96, 1, 60),
                             {4, 6, 8, 10, 12}, pot, &skips);
  EXPECT_EQ(skips, 0);
  EXPECT_EQ(n, 5);
  ASSERT_EQ(pot.size(), 5u);
  for (std::size_t k = 0; k < pot.size(); ++k) {
    EXPECT_LE(pot[k].worst, 1.5) << k;
    EXPECT_LE(pot[k].worst_local, 1.5) << k;
  }
  for (std::size_t k = 0; k < pot.size(); ++k) {
    EXPECT_LT(pot[k].departure, pot[k].departure_crossfade) << k;
    EXPECT_GE(pot[k].spread, 0.999) << k;
    EXPECT_GE(pot[k].speed, 0.85) << k;  // slowed only where the steps need it (0.90-1.00)
  }
}

TEST(Loop, LakeSeamsAwayFromItsSkippedFrames) {
  // The lake clip (10 fps) skips a frame now and then (steps of 1.5-2.4x its median): a blend
  // over a skip inherits it, whatever the blend. Loops whose blended windows avoid the skips
  // (the clip allows K up to 8) are measured. The lake changes slowly and its blended pairs
  // are unrelated (spatial correlation about -0.2): keeping the spread, the path from the last
  // plain frame A_0 to B_K is at least the arc between them, 1.15 source steps a frame at
  // K = 4, so with the blocks' own motion in quadrature the thesis-speed seam was 1.55x
  // there. The blocks play slowed through the seam (author/loop_profile.h), so every step,
  // for every K, is within 1.5x, nearer an ordinary step than a plain crossfade's, and
  // without the crossfade's flattening (its sigma falls to ~0.6 of the target; the seam's
  // stays at it). Figures in docs/authoring_ops.md.
  std::vector<SeamFigures> lake;
  int skips = 0;
  const int n = seam_figures("lake", test::lake_patch(70), {4, 5, 6, 7, 8}, lake, &skips);
  EXPECT_GE(skips, 1);  // why the windows are chosen: the clip does skip
  ASSERT_EQ(n, 5);
  for (std::size_t k = 0; k < lake.size(); ++k) {
    EXPECT_LE(lake[k].worst, 1.5) << k;
    EXPECT_LE(lake[k].worst_local, 1.5) << k;
    EXPECT_LT(lake[k].departure, lake[k].departure_crossfade) << k;
    EXPECT_GE(lake[k].spread, 0.999) << k;  // not won by flattening the water
    EXPECT_LT(lake[k].spread_crossfade, 0.7) << k;
  }
}

TEST(Loop, RejectsBadOverlaps) {
  auto src = test::synthetic_patch(4, 4, 10, 25, [](int, int, int, int t) { return t; });
  EXPECT_EQ(error_of([&] { make_loop(src, 0); }), "loop overlap 0 must be at least 1 frame");
  EXPECT_EQ(error_of([&] { make_loop(src, 6); }),
            "loop overlap 6 frames is more than half the patch's 10 frames");
  EXPECT_EQ(make_loop(src, 5)->frames(), 5);
}

}  // namespace
}  // namespace wc
