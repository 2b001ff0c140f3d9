// Heights rebuilt from velocities (thesis eq. 3.40, Section 3.4) and the height error
// (eq. 3.46): exact cases (no motion, uniform divergence, translation), and an analytic
// standing wave whose velocity is recovered by the mass-conserving flow: the recovered
// divergence against -h_t/d, and the heights rebuilt from it against the wave.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "recon/mass_flow.h"
#include "tests/support/fields.h"

namespace wc {
namespace {

using test_support::kPi;
using test_support::make_field;

double max_abs_diff(const Field& a, const Field& b, int margin) {
  double m = 0;
  for (int y = margin; y < a.height() - margin; ++y)
    for (int x = margin; x < a.width() - margin; ++x)
      m = std::max(m, std::abs(double(a(x, y)) - b(x, y)));
  return m;
}

TEST(HeightError, IsTheMeanAbsoluteDifference) {
  const Field a = make_field(8, 5, [](double x, double y) { return 0.1 * x - 0.2 * y; });
  const Field b = make_field(8, 5, [](double x, double y) { return 0.1 * x - 0.2 * y + 0.25; });
  EXPECT_NEAR(height_error(a, b), 0.25, 1e-6);
  // Half the pixels off by +0.5, half by -0.1: mean |difference| 0.3.
  const Field c = make_field(
      8, 5, [&](double x, double y) { return 0.1 * x - 0.2 * y + (int(x) % 2 ? 0.5 : -0.1); });
  EXPECT_NEAR(height_error(a, c), 0.3, 1e-6);
  EXPECT_EQ(height_error(a, a), 0.0);
  EXPECT_THROW(height_error(a, Field(5, 8)), Error);
}

TEST(RebuildHeights, NoMotionKeepsTheHeights) {
  const Field h =
      make_field(20, 16, [](double x, double y) { return 0.2 * std::sin(x / 3 + y / 5); });
  for (bool adv : {false, true}) {
    MassFlowParams p;
    p.advection = adv;
    const Field r = rebuild_height_step(h, Field(20, 16), Field(20, 16), p);
    EXPECT_LT(max_abs_diff(r, h, 0), 1e-6);
  }
}

TEST(RebuildHeights, UniformDivergenceScalesTheDepth) {
  // u = c (x - 10): u_x = c everywhere inside, so d(t+1) = d (1 - c) (eq. 3.40).
  const double c = 0.02;
  const Field h =
      make_field(21, 15, [](double x, double y) { return 0.1 * std::cos(x / 4) * y / 15; });
  const Field u = make_field(21, 15, [&](double x, double) { return c * (x - 10); });
  MassFlowParams p;
  p.base_depth = 1.5f;
  const Field r = rebuild_height_step(h, u, Field(21, 15), p);
  const Field want = make_field(
      21, 15, [&](double x, double y) { return (1.5 + h(int(x), int(y))) * (1 - c) - 1.5; });
  EXPECT_LT(max_abs_diff(r, want, 1), 1e-6);
}

TEST(RebuildHeights, AdvectionTranslatesTheSurface) {
  // A uniform velocity has no divergence: without advection nothing changes; with advection
  // the semi-Lagrangian step moves the surface by (u, v): d(x) <- d(x - u) (bilinear).
  const double u0 = 0.6, v0 = -0.3;
  auto wave = [](double x, double y) { return 0.1 * std::sin(x / 6) * std::cos(y / 7); };
  const Field h = make_field(40, 30, wave);
  const Field u(40, 30, float(u0)), v(40, 30, float(v0));
  MassFlowParams p;
  EXPECT_LT(max_abs_diff(rebuild_height_step(h, u, v, p), h, 0), 1e-6);
  p.advection = true;
  const Field moved = rebuild_height_step(h, u, v, p);
  const Field want = make_field(40, 30, [&](double x, double y) { return wave(x - u0, y - v0); });
  // Bilinear interpolation of a wave of wavelength ~40 px: error ~ |h"| / 8 ~ 5e-4.
  EXPECT_LT(max_abs_diff(moved, want, 2), 1e-3);
  EXPECT_GT(max_abs_diff(moved, h, 2), 5e-3);  // it did move
}

TEST(RebuildHeights, DepthIsClampedAwayFromZero) {
  MassFlowParams p;
  p.min_depth = 0.05f;
  const Field h(6, 6, -2.0f);  // below the ground: depth clamps to min_depth
  const Field r = rebuild_height_step(h, Field(6, 6), Field(6, 6), p);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_FLOAT_EQ(r.data()[i], 0.05f - 1.0f);
}

// A standing shallow-water wave h = A cos(ωt) cos(k X) cos(k Y), X = x + 1/2 (zero slope at
// the borders, as the copied border pixels assume), on base depth H0 = 1. Its velocity is a
// potential flow u = ∇φ, ∇²φ = -h_t / d. The energy α²|∇u|²/3 + β²(div u + w_z)² (the
// discretisation's continuum limit, docs/recon_mass.md) trades smoothness against mass:
// for a smooth wave its minimiser has div u = -w_z β² / (β² + α²/3), i.e. 3/4 of the
// target for α = β = 1, approaching it as β grows.
struct WaveResult {
  double ratio = 0;      // least-squares fit of div u against -w_z (interior)
  double rel_error = 0;  // ‖div u + w_z‖ / ‖w_z‖ (interior)
  double max_ed = 0;     // largest eq. 3.46 error of the rebuilt heights over the clip
  double amplitude = 0;
};

WaveResult standing_wave(float beta, bool advection) {
  const int n = 64, frames = 9, margin = 8;
  const double amp = 0.05, k = 2 * kPi / n, omega = 2 * kPi / 16;
  auto h_at = [&](int t) {
    return make_field(n, n, [&](double x, double y) {
      return amp * std::cos(omega * t) * std::cos(k * (x + 0.5)) * std::cos(k * (y + 0.5));
    });
  };
  MassFlowParams p;
  p.brightness = false;
  p.advection = advection;
  p.beta = beta;
  p.epsilon = 1e-5f;
  WaveResult r;
  r.amplitude = amp;
  double num = 0, den = 0, err = 0;
  Field rebuilt = h_at(0);
  FlowResult prev;
  for (int t = 0; t + 1 < frames; ++t) {
    const Field h0 = h_at(t), h1 = h_at(t + 1);
    const FlowResult f = solve_mass_flow(Field(), Field(), h0, h1, p, t ? &prev : nullptr);
    prev = f;
    const Field ux = central_dx(f.u), vy = central_dy(f.v);
    Field wz(n, n);
    for (std::size_t i = 0; i < wz.size(); ++i)
      wz.data()[i] = (h1.data()[i] - h0.data()[i]) / (p.base_depth + h0.data()[i]);
    for (int y = margin; y < n - margin; ++y)
      for (int x = margin; x < n - margin; ++x) {
        const double div = ux(x, y) + vy(x, y), w = wz(x, y);
        num += -div * w;
        den += w * w;
        err += (div + w) * (div + w);
      }
    rebuilt = rebuild_height_step(rebuilt, f.u, f.v, p);
    r.max_ed = std::max(r.max_ed, height_error(h1, rebuilt));
  }
  r.ratio = num / den;
  r.rel_error = std::sqrt(err / den);
  return r;
}

TEST(MassFlowAnalytic, StandingWaveDivergenceAndRebuiltHeights) {
  for (bool adv : {false, true}) {
    for (float beta : {1.0f, 5.0f}) {
      const WaveResult r = standing_wave(beta, adv);
      const double predicted = beta * beta / (beta * beta + 1.0 / 3);
      std::printf(
          "[standing wave, %s, alpha 1, beta %.0f] div u / (-h_t/d) = %.4f "
          "(predicted %.4f), relative error %.4f; rebuilt heights: max ED %.5f = "
          "%.3f of the amplitude\n",
          adv ? "advection" : "no advection", beta, r.ratio, predicted, r.rel_error, r.max_ed,
          r.max_ed / r.amplitude);
      EXPECT_NEAR(r.ratio, predicted, 0.01);
      if (beta > 1) {
        EXPECT_LT(r.rel_error, 0.05);
        EXPECT_LT(r.max_ed, 0.03 * r.amplitude);
      } else {
        EXPECT_LT(r.rel_error, 0.3);
        EXPECT_LT(r.max_ed, 0.3 * r.amplitude);
      }
    }
  }
}

}  // namespace
}  // namespace wc
