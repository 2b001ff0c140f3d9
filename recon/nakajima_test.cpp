// Nakajima et al.'s continuity-constrained flow: the solver against a direct minimisation of
// the discrete energy, the effect of the divergence penalty on analytic motions, and the
// Middlebury pairs.
#include "recon/nakajima.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "recon/flow_metrics.h"
#include "recon/horn_schunck.h"

namespace wc {
namespace {

// The discrete energy whose gradient is eqs. 3.35–3.36 (w_z = 0), written plainly with
// clamped neighbours: ½Σ(a u + b v + c)² + ½α² Σ_p Σ_q w_pq (u_p − u_q)²/2 (the same for v;
// w = 1/6 axial, 1/12 diagonal) + γ² [½Σ(Δx⁺u)² + ½Σ(Δy⁺v)² + Σ D_x u · D_y v], with D the
// clamped central difference and Δ⁺ the forward difference inside the image.
double energy(const BrightnessTerm& t, float alpha, float gamma, const std::vector<double>& x) {
  const int w = t.a.width(), h = t.a.height(), n = w * h;
  auto U = [&](int i, int j) { return x[std::clamp(j, 0, h - 1) * w + std::clamp(i, 0, w - 1)]; };
  auto V = [&](int i, int j) {
    return x[n + std::clamp(j, 0, h - 1) * w + std::clamp(i, 0, w - 1)];
  };
  double data = 0, smooth = 0, div = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double r = t.a(i, j) * U(i, j) + t.b(i, j) * V(i, j) + t.c(i, j);
      data += 0.5 * r * r;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (di == 0 && dj == 0) continue;
          const double wq = (di == 0 || dj == 0) ? 1.0 / 6.0 : 1.0 / 12.0;
          const double du = U(i, j) - U(i + di, j + dj), dv = V(i, j) - V(i + di, j + dj);
          smooth += 0.25 * wq * (du * du + dv * dv);
        }
      if (i + 1 < w) div += 0.5 * std::pow(U(i + 1, j) - U(i, j), 2);
      if (j + 1 < h) div += 0.5 * std::pow(V(i, j + 1) - V(i, j), 2);
      div += 0.5 * (U(i + 1, j) - U(i - 1, j)) * 0.5 * (V(i, j + 1) - V(i, j - 1));
    }
  return data + double(alpha) * alpha * smooth + double(gamma) * gamma * div;
}

TEST(Nakajima, SolverReachesTheMinimiserOfTheDiscreteEnergy) {
  for (auto [w, h] : {std::pair{6, 5}, std::pair{5, 4}, std::pair{3, 3}}) {
    std::mt19937 rng(w * 7 + h);
    std::uniform_real_distribution<float> d(-1.5f, 1.5f);
    BrightnessTerm t{Field(w, h), Field(w, h), Field(w, h)};
    for (std::size_t i = 0; i < t.a.size(); ++i)
      t.a.data()[i] = d(rng), t.b.data()[i] = d(rng), t.c.data()[i] = d(rng);
    const float alpha = 1.0f, gamma = 2.5f;
    // The energy is quadratic: its Hessian and gradient at 0 from finite differences (exact
    // for a quadratic up to rounding).
    const int m = 2 * w * h;
    std::vector<double> x(std::size_t(m), 0.0);
    const double e0 = energy(t, alpha, gamma, x);
    std::vector<double> ei(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) {
      x[std::size_t(i)] = 1.0;
      ei[std::size_t(i)] = energy(t, alpha, gamma, x);
      x[std::size_t(i)] = 0.0;
    }
    Eigen::MatrixXd H(m, m);
    Eigen::VectorXd g(m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        x[std::size_t(i)] += 1.0, x[std::size_t(j)] += 1.0;
        H(i, j) = energy(t, alpha, gamma, x) - ei[std::size_t(i)] - ei[std::size_t(j)] + e0;
        x[std::size_t(i)] = 0.0, x[std::size_t(j)] = 0.0;
      }
    for (int i = 0; i < m; ++i) g(i) = ei[std::size_t(i)] - e0 - 0.5 * H(i, i);
    ASSERT_GT(H.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0);
    const Eigen::VectorXd exact = H.ldlt().solve(-g);
    Field u, v;
    FlowSolverParams sp;
    sp.alpha = alpha;
    sp.gamma = gamma;
    sp.epsilon = 1e-6f;
    sp.max_iterations = 50000;
    const FlowSolverReport rep = solve_flow_system(t, sp, u, v);
    EXPECT_LT(rep.iterations, sp.max_iterations) << w << "x" << h;
    for (int i = 0; i < w * h; ++i) {
      EXPECT_NEAR(u.data()[i], exact(i), 2e-4) << w << "x" << h << " pixel " << i;
      EXPECT_NEAR(v.data()[i], exact(w * h + i), 2e-4) << w << "x" << h << " pixel " << i;
    }
  }
}

float texture(double x, double y) {
  const double two_pi = 2.0 * std::numbers::pi;
  return float(0.5 + 0.18 * std::sin(two_pi * x / 61.0 + 0.3) * std::cos(two_pi * y / 47.0) +
               0.12 * std::sin(two_pi * (x + 0.6 * y) / 31.0) +
               0.08 * std::cos(two_pi * (0.4 * x - y) / 23.0));
}

// I2(x) = I1(x − w(x)) for a small motion w given analytically: the flow is ≈ w.
template <typename Motion>
std::pair<Field, Field> moved(int n, const Motion& motion) {
  Field a(n, n), b(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const auto [u, v] = motion(double(x), double(y));
      a(x, y) = texture(x, y);
      b(x, y) = texture(x - u, y - v);
    }
  return {a, b};
}

double mean_abs_divergence(const FlowField& f, int margin) {
  double s = 0;
  long cnt = 0;
  for (int y = margin; y < f.u.height() - margin; ++y)
    for (int x = margin; x < f.u.width() - margin; ++x, ++cnt)
      s += std::fabs(0.5 * (f.u(x + 1, y) - f.u(x - 1, y)) + 0.5 * (f.v(x, y + 1) - f.v(x, y - 1)));
  return s / double(cnt);
}

template <typename Motion>
double error_to(const FlowField& f, const Motion& motion, int margin) {
  double s = 0;
  long cnt = 0;
  for (int y = margin; y < f.u.height() - margin; ++y)
    for (int x = margin; x < f.u.width() - margin; ++x, ++cnt) {
      const auto [u, v] = motion(double(x), double(y));
      s += std::hypot(f.u(x, y) - u, f.v(x, y) - v);
    }
  return s / double(cnt);
}

TEST(Nakajima, DivergencePenaltyFavoursIncompressibleMotion) {
  const int n = 96;
  const double c = (n - 1) / 2.0;
  // A rotation (divergence-free) and an expansion (divergence 2k), both under 1 px here.
  auto rotation = [c](double x, double y) { return std::pair{-0.015 * (y - c), 0.015 * (x - c)}; };
  auto expansion = [c](double x, double y) { return std::pair{0.015 * (x - c), 0.015 * (y - c)}; };
  NakajimaParams hs;  // γ = 0: plain Horn–Schunck, single scale, one linearisation
  hs.gamma = 0.0f;
  hs.epsilon = 1e-6f;  // tightly converged, so the two minimisers are compared
  hs.max_iterations = 20000;
  NakajimaParams nk = hs;
  nk.gamma = 16.0f;
  const auto [r1, r2] = moved(n, rotation);
  const FlowField rot_hs = nakajima_flow(r1, r2, hs), rot_nk = nakajima_flow(r1, r2, nk);
  const auto [e1, e2] = moved(n, expansion);
  const FlowField exp_hs = nakajima_flow(e1, e2, hs), exp_nk = nakajima_flow(e1, e2, nk);
  const int m = 10;
  // The penalty removes divergence: always less of it than Horn–Schunck finds.
  EXPECT_LT(mean_abs_divergence(rot_nk, m), mean_abs_divergence(rot_hs, m));
  EXPECT_LT(mean_abs_divergence(exp_nk, m), 0.95 * mean_abs_divergence(exp_hs, m));
  // On the rotation that costs nothing (the true flow has none); on the expansion it does.
  EXPECT_LT(error_to(rot_nk, rotation, m), 1.05 * error_to(rot_hs, rotation, m));
  EXPECT_LT(error_to(rot_nk, rotation, m), 0.1);
  EXPECT_GT(error_to(exp_nk, expansion, m), error_to(exp_hs, expansion, m));
}

TEST(Nakajima, GammaZeroIsHornSchunck) {
  const auto [a, b] = moved(64, [](double, double) { return std::pair{0.4, -0.3}; });
  NakajimaParams np;
  np.gamma = 0.0f;
  HornSchunckParams hp;
  hp.scales = np.scales, hp.warps = np.warps, hp.epsilon = np.epsilon;
  hp.max_iterations = np.max_iterations, hp.omega = np.omega, hp.presmoothing = np.presmoothing;
  hp.cold_start_iterations = np.max_iterations;
  const FlowField f = nakajima_flow(a, b, np), g = horn_schunck(a, b, hp);
  for (std::size_t i = 0; i < f.u.size(); ++i) {
    ASSERT_EQ(f.u.data()[i], g.u.data()[i]);
    ASSERT_EQ(f.v.data()[i], g.v.data()[i]);
  }
}

TEST(Nakajima, MiddleburyCoarseToFineIsAFlow) {
  const std::string d = std::string(WATERCAST_SHARED_DATA) + "/flow/RubberWhale/";
  const Field a = read_grey_image(d + "frame10.png"), b = read_grey_image(d + "frame11.png");
  NakajimaParams np;
  np.scales = 0, np.warps = 10, np.max_iterations = 20, np.epsilon = 1e-3f;
  np.omega = 1.8f, np.presmoothing = 0.8f;
  const FlowErrors e = flow_errors(nakajima_flow(a, b, np), read_flo(d + "flow10.flo"));
  std::printf("RubberWhale Nakajima (gamma 7, coarse-to-fine) AEPE %.3f AAE %.2f\n", e.aepe,
              e.aae_deg);
  EXPECT_LT(e.aepe, 0.3);
}

TEST(Nakajima, RejectsBadParameters) {
  const Field a(8, 8, 0.5f);
  NakajimaParams p;
  p.gamma = -1.0f;
  EXPECT_THROW(nakajima_flow(a, a, p), UsageError);
  p = {};
  p.alpha = -3.0f;
  EXPECT_THROW(nakajima_flow(a, a, p), UsageError);
  EXPECT_THROW(nakajima_flow(a, Field(8, 9, 0.5f), NakajimaParams{}), Error);
}

}  // namespace
}  // namespace wc
