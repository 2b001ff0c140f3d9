// Mass-conserving flow (thesis eqs. 3.11-3.39, Section 3.4): the cube derivatives on a linear
// ramp, the closed form (3.38-3.39) against a direct solve of (3.37), one Jacobi sweep against
// the thesis's per-pixel formulas written out independently here, the extension's per-pixel
// system against its Euler-Lagrange equations, the multigrid solver against a sparse direct
// solve, and on a real frame pair of the boiling pot: Fast vs a tight solve vs Jacobi at
// ε = 0.001, with timings.
#include "recon/mass_flow.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/progress.h"
#include "recon/mass_flow_solver.h"
#include "recon/normalise_heights.h"
#include "recon/preprocess.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/video_reader.h"

namespace wc {
namespace {

const char* kPot = WATERCAST_SHARED_DATA "/video/boiling_pot_352x288.avi";

// The boiling pot as the recon pipeline prepares it: frames 1..n, the crop (full frame when
// roi.w == 0), luminance, Gaussian σ = 1, Tsai-Shah (2 iterations, frontal light), the clip's
// robust range mapped to [0,1], the frame mean removed (eq. 3.8).
struct Clip {
  std::vector<Field> brightness, heights;
};
Clip load_pot(int n, Roi roi = {60, 40, 240, 160}) {
  VideoReader reader(kPot);
  Clip c;
  Field lum;
  while (int(c.brightness.size()) < n && reader.read(lum)) {
    const Field f = gaussian_lowpass(roi.w ? crop(lum, roi) : lum, 1.0f);
    c.brightness.push_back(f);
    c.heights.push_back(sfs_tsai_shah(f, SfsParams{}));
  }
  const HeightRange r = robust_range(c.heights);
  for (Field& h : c.heights) {
    rescale_to_unit(h, r);
    remove_frame_mean(h);
  }
  return c;
}

Field random_field(int w, int h, std::mt19937& rng, float lo, float hi) {
  std::uniform_real_distribution<float> d(lo, hi);
  Field f(w, h);
  for (std::size_t i = 0; i < f.size(); ++i) f.data()[i] = d(rng);
  return f;
}

double rms_distance(const Field& a, const Field& b, const Field& c, const Field& d) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double du = a.data()[i] - c.data()[i], dv = b.data()[i] - d.data()[i];
    s += du * du + dv * dv;
  }
  return std::sqrt(s / double(a.size()));
}

double max_distance(const Field& a, const Field& b, const Field& c, const Field& d) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    m = std::max({m, std::abs(double(a.data()[i]) - c.data()[i]),
                  std::abs(double(b.data()[i]) - d.data()[i])});
  return m;
}

TEST(BrightnessDerivatives, CubeAveragesOnALinearRamp) {
  // E = 0.01 x + 0.02 y + 0.05 t: every first difference along the cube's edges is exact.
  Field e0(9, 7), e1(9, 7);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) {
      e0(x, y) = 0.01f * x + 0.02f * y;
      e1(x, y) = e0(x, y) + 0.05f;
    }
  const BrightnessDerivatives d = brightness_derivatives(e0, e1);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_NEAR(d.ex(x, y), 0.01f, 1e-6);
      EXPECT_NEAR(d.ey(x, y), 0.02f, 1e-6);
      EXPECT_NEAR(d.et(x, y), 0.05f, 1e-6);
    }
  // Past the last column the neighbour copies the border: no x difference there.
  EXPECT_NEAR(d.ex(8, 3), 0.0f, 1e-7);
  EXPECT_NEAR(d.et(8, 6), 0.05f, 1e-6);
}

TEST(ClosedForm, EqualsDirectSolveOfTheTwoByTwoSystem) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> g(-1.0f, 1.0f), pos(0.2f, 2.0f);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    PixelTerms t{g(rng), g(rng), g(rng), g(rng), g(rng), g(rng),
                 g(rng), g(rng), g(rng), g(rng), g(rng)};
    const float alpha = pos(rng), beta = pos(rng);
    const double a2 = double(alpha) * alpha, b2 = double(beta) * beta;
    // Eq. 3.37.
    Eigen::Matrix2d m;
    m << t.ex * t.ex + a2 + b2, t.ex * t.ey, t.ex * t.ey, t.ey * t.ey + a2 + b2;
    const Eigen::Vector2d rhs(a2 * t.ubar + b2 * (t.utilde + t.vyx + t.wzx) - t.ex * t.et,
                              a2 * t.vbar + b2 * (t.vtilde + t.uxy + t.wzy) - t.ey * t.et);
    const Eigen::Vector2d z = m.partialPivLu().solve(rhs);
    const PixelVelocity c = closed_form_update(t, alpha, beta);
    worst = std::max({worst, std::abs(c.u - z(0)), std::abs(c.v - z(1))});
  }
  EXPECT_LT(worst, 1e-5);
}

// The thesis's terms at pixel (x, y), read with clamped neighbours, written independently.
PixelTerms thesis_terms(const Field& u, const Field& v, const Field& wz,
                        const BrightnessDerivatives& e, int x, int y) {
  auto U = [&](int i, int j) { return u.clamped(x + i, y + j); };
  auto V = [&](int i, int j) { return v.clamped(x + i, y + j); };
  auto W = [&](int i, int j) { return wz.clamped(x + i, y + j); };
  PixelTerms t;
  t.ex = e.ex(x, y);
  t.ey = e.ey(x, y);
  t.et = e.et(x, y);
  t.ubar = (U(-1, 0) + U(0, 1) + U(1, 0) + U(0, -1)) / 6 +
           (U(-1, -1) + U(-1, 1) + U(1, 1) + U(1, -1)) / 12;
  t.vbar = (V(-1, 0) + V(0, 1) + V(1, 0) + V(0, -1)) / 6 +
           (V(-1, -1) + V(-1, 1) + V(1, 1) + V(1, -1)) / 12;
  t.utilde = (U(-1, 0) + U(1, 0)) / 2;
  t.vtilde = (V(0, -1) + V(0, 1)) / 2;
  t.uxy = (U(1, 1) + U(-1, -1) - U(1, -1) - U(-1, 1)) / 4;
  t.vyx = (V(1, 1) + V(-1, -1) - V(1, -1) - V(-1, 1)) / 4;
  t.wzx = (W(1, 0) - W(-1, 0)) / 2;
  t.wzy = (W(0, 1) - W(0, -1)) / 2;
  return t;
}

TEST(JacobiSweep, ThesisStencilsAreTheClosedFormAtEveryPixel) {
  // FlowDiscretisation::Thesis: eqs. 3.25-3.34 literally, neighbours past the border copied,
  // one sweep = eqs. 3.38-3.39 at every pixel.
  std::mt19937 rng(11);
  const int w = 13, h = 11;
  const Field e0 = random_field(w, h, rng, 0, 1), e1 = random_field(w, h, rng, 0, 1);
  const Field h0 = random_field(w, h, rng, -0.3f, 0.3f), h1 = random_field(w, h, rng, -0.3f, 0.3f);
  const Field u = random_field(w, h, rng, -1, 1), v = random_field(w, h, rng, -1, 1);
  MassFlowParams p;
  p.alpha = 0.8f;
  p.beta = 1.3f;
  p.discretisation = FlowDiscretisation::Thesis;
  const FlowSystem s = build_flow_system(e0, e1, h0, h1, p);
  Field un, vn;
  jacobi_sweep(s, u, v, un, vn);
  // w_z of eq. 3.17 with d = H0 + h.
  Field wz(w, h);
  for (std::size_t i = 0; i < wz.size(); ++i)
    wz.data()[i] = (h1.data()[i] - h0.data()[i]) / (p.base_depth + h0.data()[i]);
  const BrightnessDerivatives e = brightness_derivatives(e0, e1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const PixelVelocity c = closed_form_update(thesis_terms(u, v, wz, e, x, y), p.alpha, p.beta);
      EXPECT_NEAR(un(x, y), c.u, 2e-5) << x << "," << y;
      EXPECT_NEAR(vn(x, y), c.v, 2e-5) << x << "," << y;
    }
}

// The discrete energy of docs/recon_mass.md, written out term by term in double:
//   Σ (Ex u + Ey v + Et)²                                         brightness (eq. 3.10)
//   + α² ½ Σ_p Σ_o w_o (|u_p - u_p+o|² + |v_p - v_p+o|²)          3x3 weights 1/6, 1/12
//   + β² Σ_p [(Dx u + Dy v + w_z)² - (Dx u)² - (Dy v)²]             mass residual (3.16, 3.41)
//   + 2 β² ½ Σ_p [½|u_p - u_p±x|² + ½|v_p - v_p±y|²]                compact u_xx, v_yy
// with neighbours past the border copied, Dx, Dy central (copy) differences, and
// w_z = a u + b v + c (a = b = 0 without advection).
struct EnergyTerms {
  Field ex, ey, et, a, b, c;
};
EnergyTerms energy_terms(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                         const MassFlowParams& p) {
  const int w = h0.width(), h = h0.height();
  EnergyTerms t{Field(w, h), Field(w, h), Field(w, h), Field(w, h), Field(w, h), Field(w, h)};
  if (p.brightness) {
    const BrightnessDerivatives d = brightness_derivatives(e0, e1);
    t.ex = d.ex, t.ey = d.ey, t.et = d.et;
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = p.base_depth + h0(x, y);
      if (p.advection) {
        t.a(x, y) = (h0.clamped(x + 1, y) - h0.clamped(x - 1, y)) / 2 / d;
        t.b(x, y) = (h0.clamped(x, y + 1) - h0.clamped(x, y - 1)) / 2 / d;
      }
      t.c(x, y) = (h1(x, y) - h0(x, y)) / d;
    }
  return t;
}
double energy(const EnergyTerms& t, const std::vector<double>& z, int w, int h, double alpha,
              double beta) {
  const int n = w * h;
  auto U = [&](int x, int y) { return z[std::clamp(y, 0, h - 1) * w + std::clamp(x, 0, w - 1)]; };
  auto V = [&](int x, int y) {
    return z[n + std::clamp(y, 0, h - 1) * w + std::clamp(x, 0, w - 1)];
  };
  const int ox[8] = {-1, 1, 0, 0, -1, -1, 1, 1}, oy[8] = {0, 0, -1, 1, -1, 1, -1, 1};
  double e = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = U(x, y), v = V(x, y);
      const double br = t.ex(x, y) * u + t.ey(x, y) * v + t.et(x, y);
      double smooth = 0;
      for (int o = 0; o < 8; ++o) {
        const double wo = o < 4 ? 1.0 / 6 : 1.0 / 12;
        smooth += wo * (std::pow(u - U(x + ox[o], y + oy[o]), 2) +
                        std::pow(v - V(x + ox[o], y + oy[o]), 2));
      }
      const double dxu = (U(x + 1, y) - U(x - 1, y)) / 2, dyv = (V(x, y + 1) - V(x, y - 1)) / 2;
      const double wz = t.a(x, y) * u + t.b(x, y) * v + t.c(x, y);
      const double mass = std::pow(dxu + dyv + wz, 2) - dxu * dxu - dyv * dyv;
      const double compact = 0.5 * (std::pow(u - U(x - 1, y), 2) + std::pow(u - U(x + 1, y), 2) +
                                    std::pow(v - V(x, y - 1), 2) + std::pow(v - V(x, y + 1), 2));
      e += br * br + alpha * alpha * 0.5 * smooth + beta * beta * (mass + compact);
    }
  return e;
}

// The default discretisation is the gradient of that energy: residual = -½ ∇E, checked
// coordinate by coordinate (E is quadratic, so a central difference with step 1 is exact).
TEST(MassFlowSystem, IsTheGradientOfTheDiscreteEnergy) {
  std::mt19937 rng(5);
  const int w = 9, h = 7;
  for (bool ext : {false, true}) {
    const Field e0 = random_field(w, h, rng, 0, 1), e1 = random_field(w, h, rng, 0, 1);
    const Field h0 = random_field(w, h, rng, -0.3f, 0.3f),
                h1 = random_field(w, h, rng, -0.3f, 0.3f);
    const Field u = random_field(w, h, rng, -1, 1), v = random_field(w, h, rng, -1, 1);
    MassFlowParams p;
    p.brightness = !ext;
    p.advection = ext;
    p.alpha = 1.1f;
    p.beta = 0.9f;
    const FlowSystem s = build_flow_system(e0, e1, h0, h1, p);
    Field ru, rv;
    flow_residual(s, u, v, ru, rv);
    const EnergyTerms t = energy_terms(e0, e1, h0, h1, p);
    std::vector<double> z(2 * std::size_t(w * h));
    for (int i = 0; i < w * h; ++i) z[i] = u.data()[i], z[w * h + i] = v.data()[i];
    for (int j = 0; j < 2 * w * h; ++j) {
      std::vector<double> zp = z, zm = z;
      zp[j] += 1;
      zm[j] -= 1;
      const double grad =
          (energy(t, zp, w, h, p.alpha, p.beta) - energy(t, zm, w, h, p.alpha, p.beta)) / 2;
      const double r = j < w * h ? ru.data()[j] : rv.data()[j - w * h];
      EXPECT_NEAR(-0.5 * grad, r, 1e-4) << "coordinate " << j << ", extension " << ext;
    }
  }
}

// The system's matrix A (A z = f, with residual f - A z), probed from flow_residual: nine
// colour classes (x mod 3, y mod 3) per component, as each pixel depends only on its 3x3
// neighbourhood.
Eigen::SparseMatrix<double> probe_matrix(const FlowSystem& s) {
  const int w = s.width, h = s.height, n = w * h;
  FlowSystem z = s;
  z.fu.fill(0);
  z.fv.fill(0);
  std::vector<Eigen::Triplet<double>> entries;
  Field ru, rv;
  for (int comp = 0; comp < 2; ++comp)
    for (int k = 0; k < 9; ++k) {
      Field e[2] = {Field(w, h), Field(w, h)};
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (x % 3 == k % 3 && y % 3 == k / 3) e[comp](x, y) = 1;
      flow_residual(z, e[0], e[1], ru, rv);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          int jx = -1, jy = -1;
          for (int i = std::max(x - 1, 0); i <= std::min(x + 1, w - 1); ++i)
            if (i % 3 == k % 3) jx = i;
          for (int j = std::max(y - 1, 0); j <= std::min(y + 1, h - 1); ++j)
            if (j % 3 == k / 3) jy = j;
          if (jx < 0 || jy < 0) continue;
          const int col = comp * n + jy * w + jx;
          if (ru(x, y) != 0) entries.emplace_back(y * w + x, col, -double(ru(x, y)));
          if (rv(x, y) != 0) entries.emplace_back(n + y * w + x, col, -double(rv(x, y)));
        }
    }
  Eigen::SparseMatrix<double> a(2 * n, 2 * n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

// The exact solution of the system: sparse LU, or sparse Cholesky (LDLᵀ) for the symmetric
// energy discretisation.
void direct_solve(const FlowSystem& s, Field& u, Field& v) {
  const int n = s.width * s.height;
  const Eigen::SparseMatrix<double> a = probe_matrix(s);
  Eigen::VectorXd f(2 * n);
  for (int i = 0; i < n; ++i) f(i) = s.fu.data()[i], f(n + i) = s.fv.data()[i];
  Eigen::VectorXd z;
  if (s.odd_borders) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ch(a);
    ASSERT_EQ(ch.info(), Eigen::Success);
    z = ch.solve(f);
  } else {
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    ASSERT_EQ(lu.info(), Eigen::Success);
    z = lu.solve(f);
  }
  u = Field(s.width, s.height);
  v = Field(s.width, s.height);
  for (int i = 0; i < n; ++i) u.data()[i] = float(z(i)), v.data()[i] = float(z(n + i));
}

MassFlowParams method_params(bool extension) {
  MassFlowParams p;
  p.brightness = !extension;
  p.advection = extension;
  return p;
}

double mean_speed(const Field& u, const Field& v) {
  double s = 0;
  for (std::size_t i = 0; i < u.size(); ++i) s += std::hypot(u.data()[i], v.data()[i]);
  return s / double(u.size());
}

// The energy discretisation is symmetric (its matrix equals its transpose); the thesis's
// literal stencils are not, and their exact solution drifts: a push on the uniform velocity
// from the borders that nothing but the weak brightness term holds back.
TEST(MassFlowSystem, EnergyIsSymmetricAndTheThesisStencilsDrift) {
  const Clip clip = load_pot(2, {100, 80, 64, 48});
  MassFlowParams p = method_params(false);
  const FlowSystem se = build_flow_system(clip.brightness[0], clip.brightness[1], clip.heights[0],
                                          clip.heights[1], p);
  p.discretisation = FlowDiscretisation::Thesis;
  const FlowSystem st = build_flow_system(clip.brightness[0], clip.brightness[1], clip.heights[0],
                                          clip.heights[1], p);
  const Eigen::SparseMatrix<double> ae = probe_matrix(se), at = probe_matrix(st);
  const Eigen::SparseMatrix<double> ae_t = ae.transpose(), at_t = at.transpose();
  EXPECT_LT((ae - ae_t).norm(), 1e-6 * ae.norm());
  EXPECT_GT((at - at_t).norm(), 1e-2 * at.norm());
  Field ue, ve, ut, vt;
  direct_solve(se, ue, ve);
  direct_solve(st, ut, vt);
  const double speed_e = mean_speed(ue, ve), speed_t = mean_speed(ut, vt);
  std::printf(
      "[64x48 basic, exact solutions] mean speed: energy %.3f, thesis stencils %.3f "
      "px/frame\n",
      speed_e, speed_t);
  EXPECT_GT(speed_t, 50.0);
  EXPECT_GT(speed_t, 20 * speed_e);
}

// Multigrid converges to the direct solution (to the float precision the system's
// conditioning allows: its near-uniform modes are held only by the weak brightness / advection
// terms), and that solution is the fixed point of the Jacobi and Gauss-Seidel iterations.
TEST(MassFlowSolvers, ConvergeToTheDirectSolution) {
  const Clip clip = load_pot(2, {100, 80, 64, 48});
  for (bool ext : {false, true}) {
    const MassFlowParams p = method_params(ext);
    const FlowSystem s = build_flow_system(clip.brightness[0], clip.brightness[1], clip.heights[0],
                                           clip.heights[1], p);
    Field ud, vd;
    direct_solve(s, ud, vd);
    const double scale = max_distance(ud, vd, Field(64, 48), Field(64, 48));
    ASSERT_GT(scale, 0.1);  // the flow is not trivially zero

    Field um(64, 48), vm(64, 48);
    MultigridParams mg;
    mg.epsilon = 1e-6;
    const SolveStats sm = solve_multigrid(s, um, vm, mg);
    const double dm = max_distance(um, vm, ud, vd);
    EXPECT_LT(dm, 0.01 * scale) << "multigrid, extension " << ext;

    Field uj, vj, ug = ud, vg = vd;
    const double jacobi_step = jacobi_sweep(s, ud, vd, uj, vj);
    const double gs_step = gauss_seidel_sweep(s, ug, vg);
    EXPECT_LT(jacobi_step, 1e-5 * scale);
    EXPECT_LT(gs_step, 1e-5 * scale);
    std::printf(
        "[64x48 %s] max |z| %.4f; multigrid %d iterations (%d sweeps): max distance "
        "%.2g; one Jacobi / Gauss-Seidel step from the direct solution: %.2g / %.2g\n",
        ext ? "extension" : "basic", scale, sm.cycles, sm.sweeps, dm, jacobi_step, gs_step);
  }
}

// The brief's comparison on a real frame pair (boiling pot frames 1-2, 240x160 at 60,40):
// distance to the exact solution (sparse Cholesky in double; a Jacobi sweep from it moves
// less than 1e-6) of the Fast solver and of the thesis's Jacobi stopped at ε = 0.001.
TEST(MassFlowSolvers, FastIsCloserToTheMinimiserThanThesisJacobi) {
  const Clip clip = load_pot(2);
  for (bool ext : {false, true}) {
    MassFlowParams p = method_params(ext);
    const FlowSystem s = build_flow_system(clip.brightness[0], clip.brightness[1], clip.heights[0],
                                           clip.heights[1], p);
    Field ut, vt, u1, v1;
    direct_solve(s, ut, vt);
    const double tight_step = jacobi_sweep(s, ut, vt, u1, v1);
    EXPECT_LT(tight_step, 1e-6);

    Stopwatch t0;
    p.solver = FlowSolverKind::Jacobi;
    const FlowResult j = solve_mass_flow(clip.brightness[0], clip.brightness[1], clip.heights[0],
                                         clip.heights[1], p);
    const double tj = t0.seconds();
    t0.restart();
    p.solver = FlowSolverKind::Fast;
    const FlowResult f = solve_mass_flow(clip.brightness[0], clip.brightness[1], clip.heights[0],
                                         clip.heights[1], p);
    const double tf = t0.seconds();
    const double dj = rms_distance(j.u, j.v, ut, vt), df = rms_distance(f.u, f.v, ut, vt);
    const double mj = max_distance(j.u, j.v, ut, vt), mf = max_distance(f.u, f.v, ut, vt);
    std::printf(
        "[240x160 %s] exact: mean speed %.3f px/frame, Jacobi step from it %.1e\n"
        "  Jacobi(0.001): %d sweeps, %.0f ms, RMS / max distance %.4f / %.4f\n"
        "  Fast:          %d iterations (%d sweeps), %.1f ms, RMS / max distance "
        "%.5f / %.5f\n",
        ext ? "extension" : "basic", mean_speed(ut, vt), tight_step, j.iterations, 1e3 * tj, dj, mj,
        f.cycles, f.iterations, 1e3 * tf, df, mf);
    EXPECT_LE(df, dj);
    EXPECT_LE(mf, mj);
    EXPECT_LT(df, 0.1 * dj);  // by a wide margin
  }
}

}  // namespace
}  // namespace wc
