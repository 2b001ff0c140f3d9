// Retiming (author/retime.h): a patch played at another frame rate lasts as long in seconds,
// keeps its speeds in pixels a second, and a looping input retimed round its loop still loops
// (the step from the last frame to the first is a step like the others).
#include "author/retime.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "author/test_water.h"

namespace wc {
namespace {

constexpr double kTau = 2 * std::numbers::pi;

// A loop of T frames at 10 fps: height sin(2 pi (t - 1) / T) (frame T + 1 would be frame 1),
// u = 2 px a frame (20 px a second).
PatchSourcePtr loop_of(int T) {
  return test::synthetic_patch(4, 3, T, 10.0, [T](int c, int, int, int t) {
    if (c == 2) return 2.0;
    return c == 0 ? std::sin(kTau * (t - 1) / T) : 0.0;
  });
}

TEST(Retime, PeriodicKeepsTheLoopSeamlessAndTheSpeed) {
  const int T = 20;
  const PatchSourcePtr r = make_retime(loop_of(T), 25.0, true);
  ASSERT_EQ(r->frames(), 50);  // 2 s at 25 fps
  EXPECT_EQ(r->fps(), 25.0);
  double max_step = 0, min_step = 1e9;
  for (int t = 1; t <= 50; ++t) {
    const PatchFrame a = r->frame(t), b = r->frame(t % 50 + 1);  // 50 -> 1: the seam
    const double step = std::fabs(b.height(0, 0) - a.height(0, 0));
    max_step = std::max(max_step, step);
    min_step = std::min(min_step, step);
    // Source time (t - 1) * T / 50 frames: linear between the samples of the sine.
    const double pos = (t - 1) * double(T) / 50;
    const int k = int(pos);
    const double f = pos - k;
    const double want = (1 - f) * std::sin(kTau * k / T) + f * std::sin(kTau * (k + 1) / T);
    EXPECT_NEAR(a.height(1, 1), want, 1e-5) << "frame " << t;
    EXPECT_NEAR(a.u(2, 1), 2.0 * 10 / 25, 1e-6);  // 20 px a second at 25 fps
  }
  // The largest step (seam included) is no larger than the sine's steepest sampled step.
  EXPECT_LE(max_step, std::sin(kTau / 50) * 1.05);
  std::printf("[ measure  ] retimed loop: steps %.4f-%.4f (the seam among them)\n", min_step,
              max_step);
}

TEST(Retime, NotPeriodicKeepsFirstAndLastFrames) {
  const PatchSourcePtr src = loop_of(20);
  const PatchSourcePtr r = make_retime(src, 25.0, false);
  ASSERT_EQ(r->frames(), 50);
  EXPECT_EQ(r->fps(), 25.0);
  EXPECT_FLOAT_EQ(r->frame(1).height(0, 0), src->frame(1).height(0, 0));
  EXPECT_FLOAT_EQ(r->frame(50).height(0, 0), src->frame(20).height(0, 0));
  // The seam of a non-periodic retime is a whole source frame: larger than its other steps.
  const double seam = std::fabs(r->frame(1).height(0, 0) - r->frame(50).height(0, 0));
  const double inner = std::fabs(r->frame(2).height(0, 0) - r->frame(1).height(0, 0));
  EXPECT_GT(seam, 1.5 * inner);
}

}  // namespace
}  // namespace wc
