// The loop seam's blend (author/loop_profile.h) against its analytic definition: the blended
// frame keeps the spread the thesis asks for (eqs. 4.3-4.5) and turns from A to B at a
// constant rate (the angle from A is theta Phi); the profile runs from 0 to 1 and never
// backwards; a seam played slowed starts at the last plain frame and ends at frame K, and its
// three blends (each block between two frames, then A to B) keep the spread.
#include "author/loop_profile.h"

#include <gtest/gtest.h>

#include <cmath>

#include "author/test_water.h"

namespace wc {
namespace {

TEST(LoopProfile, SphericalBlendKeepsTheSpreadAndTurnsEvenly) {
  PairStats s;
  s.ma = 0.3, s.mb = -0.1, s.va = 4.0, s.vb = 1.0, s.cov = -0.5;  // rho = -0.25
  const double phi = std::acos(s.cov / std::sqrt(s.va * s.vb));
  for (double th : {0.0, 0.2, 0.5, 0.8, 1.0}) {
    const BlendCoefficients c = loop_blend_coefficients(s, th);
    const double var = c.ca * c.ca * s.va + c.cb * c.cb * s.vb + 2 * c.ca * c.cb * s.cov;
    const double target = (1 - th) * 2.0 + th * 1.0;
    EXPECT_NEAR(std::sqrt(var), target, 1e-12) << th;
    EXPECT_NEAR(c.mu, (1 - th) * s.ma + th * s.mb, 1e-12) << th;
    // Angle between the blend and A: cos = <X, A> / (|X| |A|).
    const double cos_a = (c.ca * s.va + c.cb * s.cov) / (std::sqrt(var) * 2.0);
    EXPECT_NEAR(std::acos(std::clamp(cos_a, -1.0, 1.0)), th * phi, 1e-9) << th;
  }
  const BlendCoefficients a = loop_blend_coefficients(s, 0), b = loop_blend_coefficients(s, 1);
  EXPECT_NEAR(a.ca, 1, 1e-12);
  EXPECT_NEAR(a.cb, 0, 1e-12);
  EXPECT_NEAR(b.ca, 0, 1e-12);
  EXPECT_NEAR(b.cb, 1, 1e-12);
}

TEST(LoopProfile, DegeneratePairsUseTheThesisBlend) {
  PairStats s;
  s.va = 1.0, s.vb = 0.0;  // B flat: no direction to turn to
  const BlendCoefficients c = loop_blend_coefficients(s, 0.25);
  // (1 - a) A + a B already has the target spread (1 - a) sigma_A + a * 0: no rescale.
  EXPECT_NEAR(c.ca, 0.75, 1e-12);
  EXPECT_NEAR(c.cb, 0.25, 1e-12);
}

TEST(LoopProfile, SlowedSeamStartsAtTheLastPlainFrameAndEndsAtFrameK) {
  // Blended frame i of a seam at speed v takes A at time v i of the end block and B at time
  // K - v (K - i) of the start block: at v = 1 the pair (A_i, B_i) of the thesis, at v = 0 the
  // last plain frame A_0 = T - K and B_K = frame K; a fractional time lies between two frames.
  const int T = 40, K = 8;
  LoopSeam seam;
  seam.theta = {0, 0.1, 0.2, 0.4, 0.5, 0.6, 0.8, 0.9, 1};
  for (int i = 1; i <= K; ++i) {
    seam.speed = 1;
    SeamFrames f = seam_frames(T, K, seam.place(i));
    EXPECT_EQ(f.frame[0], T - K + i);
    EXPECT_EQ(f.frame[2], i);
    EXPECT_EQ(f.fa, 0.0);
    EXPECT_EQ(f.fb, 0.0);
    seam.speed = 0;
    f = seam_frames(T, K, seam.place(i));
    EXPECT_EQ(f.frame[0], T - K);
    EXPECT_EQ(f.frame[2], K);
  }
  seam.speed = 0.5;
  const SeamFrames f = seam_frames(T, K, seam.place(3));  // s = 1.5, r = 5.5
  EXPECT_EQ(f.frame[0], T - K + 1);
  EXPECT_EQ(f.frame[1], T - K + 2);
  EXPECT_EQ(f.frame[2], 5);
  EXPECT_EQ(f.frame[3], 6);
  EXPECT_NEAR(f.fa, 0.5, 1e-12);
  EXPECT_NEAR(f.fb, 0.5, 1e-12);
}

TEST(LoopProfile, SeamWeightsKeepTheSpreadAtEachBlend) {
  // Four frames' statistics (a positive definite covariance): the blended channel's variance,
  // from the weights, is (1 - theta) sigma_A + theta sigma_B squared, sigma_A = (1 - fa)
  // sigma_0 + fa sigma_1, sigma_B likewise; its mean (1 - theta) m_A + theta m_B; and with
  // whole times the weights are loop_blend_coefficients' on F_0 and F_2.
  SeamFrameStats st;
  const double m[4] = {0.1, 0.2, -0.3, 0.05}, sd[4] = {1.0, 1.2, 0.8, 0.9};
  const double rho[4][4] = {
      {1, 0.8, -0.2, -0.1}, {0.8, 1, -0.15, -0.2}, {-0.2, -0.15, 1, 0.85}, {-0.1, -0.2, 0.85, 1}};
  for (int a = 0; a < 4; ++a) {
    st.m[a] = m[a];
    for (int b = 0; b < 4; ++b) st.c[a][b] = rho[a][b] * sd[a] * sd[b];
  }
  for (double fa : {0.0, 0.3, 0.7})
    for (double fb : {0.0, 0.5})
      for (double th : {0.0, 0.25, 0.6, 1.0}) {
        const SeamWeights w = seam_weights(st, fa, fb, th);
        double var = 0;
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) var += w.w[a] * w.w[b] * st.c[a][b];
        const double sa = (1 - fa) * sd[0] + fa * sd[1], sb = (1 - fb) * sd[2] + fb * sd[3];
        EXPECT_NEAR(std::sqrt(var), (1 - th) * sa + th * sb, 1e-12) << fa << " " << fb << " " << th;
        const double ma = (1 - fa) * m[0] + fa * m[1], mb = (1 - fb) * m[2] + fb * m[3];
        EXPECT_NEAR(w.mu, (1 - th) * ma + th * mb, 1e-12);
      }
  PairStats p{m[0], m[2], st.c[0][0], st.c[2][2], st.c[0][2]};
  const BlendCoefficients c = loop_blend_coefficients(p, 0.4);
  const SeamWeights w = seam_weights(st, 0, 0, 0.4);
  EXPECT_NEAR(w.w[0], c.ca, 1e-12);
  EXPECT_NEAR(w.w[2], c.cb, 1e-12);
  EXPECT_EQ(w.w[1], 0.0);
  EXPECT_EQ(w.w[3], 0.0);
}

TEST(LoopProfile, RunsFromZeroToOneWithoutGoingBack) {
  auto pot = test::pot_patch(70, 90, 64, 48, 1, 40);
  for (int K : {1, 2, 5, 10}) {
    const std::vector<double> th = loop_seam(*pot, K).theta;
    ASSERT_EQ(th.size(), std::size_t(K) + 1);
    EXPECT_EQ(th.front(), 0.0);
    EXPECT_EQ(th.back(), 1.0);
    for (int i = 1; i <= K; ++i) EXPECT_GE(th[std::size_t(i)], th[std::size_t(i - 1)]) << K;
  }
}

}  // namespace
}  // namespace wc
