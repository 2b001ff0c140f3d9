// Horn–Schunck against the Middlebury ground truth (../shared/data/flow), an analytic
// translation, and a direct solve of the per-pixel equations (thesis eqs. 3.35–3.36, γ = 0).
#include "recon/horn_schunck.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "core/parallel.h"
#include "recon/flow_metrics.h"
#include "recon/image_pyramid.h"
#include "recon/warp.h"

namespace wc {
namespace {

const std::string kFlowData = std::string(WATERCAST_SHARED_DATA) + "/flow/";

struct Pair {
  Field f1, f2;
  FlowField truth;
};

Pair load_pair(const std::string& name) {
  const std::string d = kFlowData + name + "/";
  return {read_grey_image(d + "frame10.png"), read_grey_image(d + "frame11.png"),
          read_flo(d + "flow10.flo")};
}

// A smooth texture in [0,1] and its copy displaced by (dx, dy): I2(x, y) = I1(x − dx, y − dy),
// so the flow from I1 to I2 is (dx, dy) everywhere.
float texture(double x, double y) {
  const double two_pi = 2.0 * std::numbers::pi;
  return float(0.5 + 0.18 * std::sin(two_pi * x / 61.0 + 0.3) * std::cos(two_pi * y / 47.0) +
               0.12 * std::sin(two_pi * (x + 0.6 * y) / 31.0) +
               0.08 * std::cos(two_pi * (0.4 * x - y) / 23.0));
}

Pair translated(int w, int h, double dx, double dy) {
  Pair p{Field(w, h), Field(w, h), {Field(w, h, float(dx)), Field(w, h, float(dy))}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      p.f1(x, y) = texture(x, y);
      p.f2(x, y) = texture(x - dx, y - dy);
    }
  return p;
}

// AEPE over the pixels at least `margin` from the border.
double interior_aepe(const FlowField& f, const FlowField& t, int margin) {
  double sum = 0;
  long n = 0;
  for (int y = margin; y < f.u.height() - margin; ++y)
    for (int x = margin; x < f.u.width() - margin; ++x, ++n)
      sum += std::hypot(f.u(x, y) - t.u(x, y), f.v(x, y) - t.v(x, y));
  return sum / double(n);
}

// IPOL 2013 multi-scale figures (α 7, 10 warps) and the accepted bound 1.1× on each.
struct Target {
  const char* pair;
  double ipol;
};
constexpr Target kTargets[] = {
    {"RubberWhale", 0.254}, {"Dimetrodon", 0.165}, {"Grove2", 0.281}, {"Venus", 0.440}};

TEST(HornSchunck, MiddleburyDefaultWithinTenPercentOfIpol) {
  for (const Target& t : kTargets) {
    const Pair p = load_pair(t.pair);
    const FlowErrors e = flow_errors(horn_schunck(p.f1, p.f2, {}), p.truth);
    std::printf("%-12s multi-scale AEPE %.3f AAE %.2f deg (IPOL %.3f)\n", t.pair, e.aepe, e.aae_deg,
                t.ipol);
    EXPECT_GT(e.known, 0.9 * double(p.f1.size())) << t.pair;
    EXPECT_LE(e.aepe, 1.1 * t.ipol) << t.pair;
    EXPECT_LT(e.aae_deg, 10.0) << t.pair;
  }
}

TEST(HornSchunck, SingleScaleIsFiniteAndNoBetterOnLargeMotions) {
  for (const char* name : {"Grove2", "Venus"}) {
    const Pair p = load_pair(name);
    const FlowErrors multi = flow_errors(horn_schunck(p.f1, p.f2, {}), p.truth);
    HornSchunckParams single;
    single.scales = 1;
    const FlowErrors one = flow_errors(horn_schunck(p.f1, p.f2, single), p.truth);
    HornSchunckParams classic = single;  // Horn & Schunck 1981: one linearisation
    classic.warps = 1;
    classic.max_iterations = 2000;
    classic.epsilon = 1e-4f;
    const FlowErrors hs81 = flow_errors(horn_schunck(p.f1, p.f2, classic), p.truth);
    std::printf("%-12s single-scale AEPE %.3f AAE %.2f; one linearisation AEPE %.3f AAE %.2f\n",
                name, one.aepe, one.aae_deg, hs81.aepe, hs81.aae_deg);
    for (const FlowErrors& e : {one, hs81}) {
      EXPECT_TRUE(std::isfinite(e.aepe) && std::isfinite(e.aae_deg)) << name;
      EXPECT_GE(e.aepe, multi.aepe) << name;
      EXPECT_LT(e.aepe, 5.0) << name;  // still a flow, not noise (the motions reach ~5 px)
    }
    EXPECT_GE(hs81.aepe, one.aepe) << name;  // warping helps even at one scale
  }
}

TEST(HornSchunck, RecoversSubpixelTranslation) {
  const Pair p = translated(96, 80, 0.6, -0.35);
  for (int scales : {0, 1}) {
    HornSchunckParams hp;
    hp.scales = scales;
    const FlowField f = horn_schunck(p.f1, p.f2, hp);
    EXPECT_LT(interior_aepe(f, p.truth, 8), 0.01) << "scales " << scales;
  }
  // The classic single linearisation still gets a sub-pixel shift right.
  HornSchunckParams classic;
  classic.scales = 1;
  classic.warps = 1;
  classic.max_iterations = 2000;
  classic.epsilon = 1e-5f;
  EXPECT_LT(interior_aepe(horn_schunck(p.f1, p.f2, classic), p.truth, 8), 0.05);
}

TEST(HornSchunck, RecoversLargeTranslationByWarping) {
  const Pair p = translated(128, 112, 4.3, 2.6);
  const double multi = interior_aepe(horn_schunck(p.f1, p.f2, {}), p.truth, 12);
  HornSchunckParams single;
  single.scales = 1;
  const double warped = interior_aepe(horn_schunck(p.f1, p.f2, single), p.truth, 12);
  HornSchunckParams classic = single;
  classic.warps = 1;
  classic.max_iterations = 2000;
  const double one = interior_aepe(horn_schunck(p.f1, p.f2, classic), p.truth, 12);
  EXPECT_LT(multi, 0.01);
  EXPECT_LT(warped, 0.02);
  EXPECT_GT(one, 0.3);  // 4 px is beyond the reach of one linearisation
}

TEST(HornSchunck, SameResultForAnyThreadCount) {
  const Pair p = translated(101, 67, 1.2, 0.7);  // odd sizes exercise every border case
  set_thread_count(1);
  const FlowField a = horn_schunck(p.f1, p.f2, {});
  set_thread_count(4);
  const FlowField b = horn_schunck(p.f1, p.f2, {});
  set_thread_count(0);
  for (std::size_t i = 0; i < a.u.size(); ++i) {
    ASSERT_EQ(a.u.data()[i], b.u.data()[i]);
    ASSERT_EQ(a.v.data()[i], b.v.data()[i]);
  }
}

// The per-pixel equations written out plainly (borders copy the nearest pixel), assembled
// into a dense matrix and solved directly: the SOR result must reach the same minimiser.
TEST(FlowSolver, MatchesDirectSolveOfHornSchunckEquations) {
  for (auto [w, h] : {std::pair{7, 6}, std::pair{6, 5}, std::pair{2, 3}}) {
    std::mt19937 rng(w * 31 + h);
    std::uniform_real_distribution<float> d(-2.0f, 2.0f);
    BrightnessTerm t{Field(w, h), Field(w, h), Field(w, h)};
    for (std::size_t i = 0; i < t.a.size(); ++i)
      t.a.data()[i] = d(rng), t.b.data()[i] = d(rng), t.c.data()[i] = d(rng);
    const float alpha = 0.8f;
    const int n = w * h;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    Eigen::VectorXd rhs(2 * n);
    auto id = [&](int x, int y) { return std::clamp(y, 0, h - 1) * w + std::clamp(x, 0, w - 1); };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int i = id(x, y);
        const double a = t.a(x, y), b = t.b(x, y), c = t.c(x, y), a2 = alpha * alpha;
        // (a² + α²) u + a b v − α² ū = −a c ; a b u + (b² + α²) v − α² v̄ = −b c
        A(i, i) += a * a + a2, A(i, n + i) += a * b, A(n + i, i) += a * b;
        A(n + i, n + i) += b * b + a2;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const double wgt = (dx == 0 || dy == 0) ? 1.0 / 6.0 : 1.0 / 12.0;
            A(i, id(x + dx, y + dy)) -= a2 * wgt;
            A(n + i, n + id(x + dx, y + dy)) -= a2 * wgt;
          }
        rhs(i) = -a * c, rhs(n + i) = -b * c;
      }
    EXPECT_LT((A - A.transpose()).norm(), 1e-12);  // the clamped stencil stays symmetric
    const Eigen::VectorXd exact = A.partialPivLu().solve(rhs);
    Field u, v;
    FlowSolverParams sp;
    sp.alpha = alpha;
    sp.epsilon = 1e-6f;
    sp.max_iterations = 20000;
    const FlowSolverReport rep = solve_flow_system(t, sp, u, v);
    EXPECT_LT(rep.iterations, sp.max_iterations);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(u.data()[i], exact(i), 1e-4) << w << "x" << h << " pixel " << i;
      EXPECT_NEAR(v.data()[i], exact(n + i), 1e-4) << w << "x" << h << " pixel " << i;
    }
  }
}

TEST(FlowSolver, CubeDerivativesOfALinearRamp) {
  // E(x, y, t) = 2x + 3y + 5t (in any units): Ex = 2, Ey = 3, Et = 5 exactly (3.11–3.13),
  // away from the last row and column where the cube is clamped.
  Field e0(6, 5), e1(6, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 6; ++x) e0(x, y) = 2.0f * x + 3.0f * y, e1(x, y) = e0(x, y) + 5.0f;
  const BrightnessTerm t = cube_derivatives(e0, e1);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_FLOAT_EQ(t.a(x, y), 2.0f);
      EXPECT_FLOAT_EQ(t.b(x, y), 3.0f);
      EXPECT_FLOAT_EQ(t.c(x, y), 5.0f);
    }
}

TEST(HornSchunck, RejectsBadParametersAndSizes) {
  const Field a(8, 8, 0.5f), b(9, 8, 0.5f);
  EXPECT_THROW(horn_schunck(a, b, {}), Error);
  HornSchunckParams p;
  p.alpha = 0.0f;
  EXPECT_THROW(horn_schunck(a, a, p), UsageError);
  p = {};
  p.warps = 0;
  EXPECT_THROW(horn_schunck(a, a, p), UsageError);
  p = {};
  p.scales = -1;
  EXPECT_THROW(horn_schunck(a, a, p), UsageError);
  p = {};
  p.omega = 2.0f;
  EXPECT_THROW(horn_schunck(a, a, p), UsageError);
  p = {};
  p.zoom = 1.0f;
  EXPECT_THROW(horn_schunck(a, a, p), UsageError);
}

TEST(HornSchunck, TinyImagesWork) {
  for (auto [w, h] : {std::pair{1, 1}, std::pair{1, 5}, std::pair{2, 2}, std::pair{3, 17}}) {
    const Pair p = translated(w, h, 0.3, 0.2);
    const FlowField f = horn_schunck(p.f1, p.f2, {});
    ASSERT_EQ(f.u.width(), w);
    ASSERT_EQ(f.u.height(), h);
    EXPECT_EQ(first_non_finite(f.u), -1);
    EXPECT_EQ(first_non_finite(f.v), -1);
  }
}

// Keys' cubic reproduces quadratics exactly, so on a quadratic the warp returns the function
// and its gradient exactly (away from the clamped border).
TEST(Warp, BicubicIsExactOnQuadratics) {
  auto q = [](double x, double y) { return 1.0 + 2.0 * x - 3.0 * y + 0.05 * x * x - 0.04 * x * y; };
  Field f(24, 20), u(24, 20, 0.37f), v(24, 20, -0.81f);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 24; ++x) f(x, y) = float(q(x, y));
  Field val, gx, gy, inside;
  warp_with_gradient(f, u, v, Interpolation::Bicubic, val, gx, gy, &inside);
  for (int y = 3; y < 16; ++y)
    for (int x = 3; x < 20; ++x) {
      const double px = x + 0.37, py = y - 0.81;
      EXPECT_NEAR(val(x, y), q(px, py), 2e-4);
      EXPECT_NEAR(gx(x, y), 2.0 + 0.1 * px - 0.04 * py, 2e-4);
      EXPECT_NEAR(gy(x, y), -3.0 - 0.04 * px, 2e-4);
      EXPECT_NEAR(sample_bicubic(f, float(px), float(py)), q(px, py), 2e-4);
    }
  EXPECT_EQ(inside(0, 0), 0.0f);  // y − 0.81 < 0: outside
  EXPECT_EQ(inside(5, 5), 1.0f);
  EXPECT_EQ(inside(23, 10), 0.0f);  // x + 0.37 > W − 1
  // warp_by_flow gives the same values.
  Field w1;
  const Field* src[1] = {&f};
  Field* dst[1] = {&w1};
  warp_by_flow(src, dst, u, v, Interpolation::Bicubic);
  for (std::size_t i = 0; i < w1.size(); ++i) EXPECT_FLOAT_EQ(w1.data()[i], val.data()[i]);
}

TEST(Pyramid, SizesSmoothingAndProlongation) {
  const auto s = pyramid_sizes(584, 388, 0.5f, 0);
  const std::vector<std::pair<int, int>> expect{
      {584, 388}, {292, 194}, {146, 97}, {73, 49}, {37, 25}};
  EXPECT_EQ(s, expect);  // down to a smaller side of at least 16 px
  EXPECT_EQ(pyramid_sizes(584, 388, 0.5f, 2).size(), 2u);
  EXPECT_EQ(pyramid_sizes(584, 388, 0.5f, 1).size(), 1u);
  EXPECT_NEAR(pyramid_sigma(0.5f), 0.6 * std::sqrt(3.0), 1e-6);
  // A Gaussian keeps a constant and a linear ramp (away from the border) unchanged.
  Field ramp(40, 30);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ramp(x, y) = 0.5f * x + 0.25f * y;
  const Field b = gaussian_blur(ramp, 1.5f);
  for (int y = 6; y < 24; ++y)
    for (int x = 6; x < 34; ++x) EXPECT_NEAR(b(x, y), ramp(x, y), 1e-4);
  const Field d = downsample(ramp, 0.5f, 20, 15);  // pixel i sits at 2i + 0.5
  for (int y = 3; y < 12; ++y)
    for (int x = 3; x < 17; ++x)
      EXPECT_NEAR(d(x, y), 0.5f * (2 * x + 0.5f) + 0.25f * (2 * y + 0.5f), 1e-4);
  // A constant coarse flow doubles when brought to twice the size.
  const FlowField up = upsample_flow({Field(20, 15, 1.25f), Field(20, 15, -0.5f)}, 40, 30);
  EXPECT_EQ(up.u.width(), 40);
  EXPECT_FLOAT_EQ(up.u(7, 9), 2.5f);
  EXPECT_FLOAT_EQ(up.v(39, 29), -1.0f);
}

}  // namespace
}  // namespace wc
