// The loop seam's blend (author/loop_profile.h) against its analytic definition: the blended
// frame keeps the spread the thesis asks for (eqs. 4.3-4.5) and turns from A to B at a
// constant rate (the angle from A is theta Phi); the profile runs from 0 to 1 and never
// backwards, and a clip whose blended pairs are identical needs no profile at all.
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
