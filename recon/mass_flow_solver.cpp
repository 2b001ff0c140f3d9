// Solvers for the per-pixel system of the mass-conserving flow (thesis eqs. 3.35-3.39 and the
// extension of Section 3.4; the system is written out in recon/mass_flow_solver.h and
// docs/recon_mass.md, its point iterations are in recon/mass_flow.cpp):
//   - Jacobi (the thesis's iteration, eqs. 3.38-3.39 at every pixel) and four-colour
//     Gauss-Seidel, until a sweep changes less than epsilon;
//   - multigrid: conjugate gradients preconditioned by one symmetric V-cycle per iteration
//     (Gauss-Seidel smoothing, colours forwards before and backwards after the coarse
//     correction; bilinear prolongation P and restriction Pᵀ/4; coarse levels rediscretised:
//     the same stencils with s1 / 2, s2 / 4 and P, a, b averaged over 2x2 cells; the coarsest
//     level, at most ~32 pixels, solved densely), or plain V-cycles for the non-symmetric
//     thesis discretisation. The coarse levels only speed the iteration up: it converges to
//     the fine system's solution, the limit of the Jacobi iteration.
// The multigrid works in the split row layout (even columns, then odd) so the Gauss-Seidel
// colours vectorise, and keeps its buffers in a per-thread workspace so the frames of a clip
// allocate nothing after the first.
#include "recon/mass_flow_solver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/field_buffer.h"
#include "core/thread_buffer.h"
#include "recon/cg_vectors.h"
#include "recon/multigrid_transfer.h"
#include "recon/solve_rows.h"

namespace wc {

namespace {

void check_shape(const FlowSystem& s, const Field& u, const Field& v) {
  if (s.width < 1 || s.height < 1 || !s.p11.same_size(u) || !u.same_size(v))
    throw Error("mass flow solver: velocity fields do not match the system's size");
}

[[noreturn]] void diverged(const char* solver, int step, double change) {
  throw Error(std::string("mass flow: the ") + solver + " iteration diverged (step " +
              std::to_string(step) + ", change " + std::to_string(change) +
              "); check alpha, beta and the depths");
}

inline std::uint32_t abs_bits(float d) {
  return std::bit_cast<std::uint32_t>(d) & 0x7fffffffu;
}

// Dense solve of the coarsest level: the matrix probed column by column.
class DenseLevel {
 public:
  explicit DenseLevel(const FlowSystem& s) : n_(s.width * s.height) {
    Eigen::MatrixXd a(2 * n_, 2 * n_);
    Field u(s.width, s.height), v(s.width, s.height), au, av;
    for (int j = 0; j < 2 * n_; ++j) {
      (j < n_ ? u : v).data()[j % n_] = 1.0f;
      flow_operator(s, u, v, nullptr, nullptr, au, av, FlowLayout::Split);
      for (int i = 0; i < n_; ++i) {
        a(i, j) = au.data()[i];
        a(n_ + i, j) = av.data()[i];
      }
      (j < n_ ? u : v).data()[j % n_] = 0.0f;
    }
    // The matrix is probed in float: an exactly singular system (no brightness, no advection:
    // uniform velocities cost nothing) shows pivots of ~1e-7 of the largest, which must count
    // as zero, or rounding in g is amplified into a uniform velocity. Genuine small pivots
    // (P of the weak terms, relative to the coarse stencil weights) are far above 1e-5.
    solver_.setThreshold(1e-5);
    solver_.compute(a);
  }
  void solve(const Field& gu, const Field& gv, Field& u, Field& v) const {
    Eigen::VectorXd f(2 * n_);
    for (int i = 0; i < n_; ++i) f(i) = gu.data()[i], f(n_ + i) = gv.data()[i];
    const Eigen::VectorXd x = solver_.solve(f);
    for (int i = 0; i < n_; ++i) u.data()[i] = float(x(i)), v.data()[i] = float(x(n_ + i));
  }

 private:
  int n_;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> solver_;
};

}  // namespace

// One level of the hierarchy: its system, the correction e, its right-hand side g, the
// residual r, and the taps of its pixels into the coarser level.
struct MultigridLevel {
  FlowSystem sys;
  Field eu, ev, gu, gv, ru, rv, tmp;
  TransferTaps taps;  // into the coarser level
  double weight = 1;
};

class MultigridWorkspace {
 public:
  std::vector<MultigridLevel> levels;  // levels[0].sys: the fine system in split layout
  std::unique_ptr<DenseLevel> dense;
  Field u, v, pu, pv, qu, qv, ru, rv, du, dv;  // split velocities, conjugate-gradient vectors
  double work = 0;

  void build(const FlowSystem& fine, const MultigridParams& p) {
    std::size_t n = 0;
    for (;; ++n) {
      if (levels.size() <= n) levels.emplace_back();
      MultigridLevel& L = levels[n];
      if (n == 0)
        split_system(fine, L.sys);
      else
        coarsen(levels[n - 1].sys, L.sys);
      const int w = L.sys.width, h = L.sys.height;
      for (Field* f : {&L.eu, &L.ev, &L.gu, &L.gv, &L.ru, &L.rv}) ensure_size(*f, w, h);
      L.weight = double(w) * h / (double(fine.width) * fine.height);
      if (w * h <= std::max(p.coarsest_pixels, 1) || (w == 1 && h == 1)) break;
      transfer_taps(w, h, L.taps);
      ensure_size(L.tmp, (w + 1) / 2, h);
    }
    levels.resize(n + 1);
    dense = std::make_unique<DenseLevel>(levels.back().sys);
  }

  // Approximate solve of A_l e = g on level l; e starts at zero unless `keep`.
  void vcycle(std::size_t l, Field& eu, Field& ev, const Field& gu, const Field& gv,
              const MultigridParams& p, bool keep) {
    MultigridLevel& L = levels[l];
    if (l + 1 == levels.size()) {
      dense->solve(gu, gv, eu, ev);
      work += L.weight;
      return;
    }
    if (!keep) eu.fill(0.0f), ev.fill(0.0f);
    constexpr FlowLayout S = FlowLayout::Split;
    // The smoothing sweeps' largest change is not read: not formed.
    for (int i = 0; i < p.pre_smooth; ++i)
      gauss_seidel_sweep(L.sys, eu, ev, gu, gv, false, S, false, i == 0 && !keep);
    flow_operator(L.sys, eu, ev, &gu, &gv, L.ru, L.rv, S);
    work += L.weight * (p.pre_smooth + p.post_smooth + 1);
    MultigridLevel& C = levels[l + 1];
    restrict_transpose(L.taps, L.tmp, L.ru, C.gu);
    restrict_transpose(L.taps, L.tmp, L.rv, C.gv);
    vcycle(l + 1, C.eu, C.ev, C.gu, C.gv, p, false);
    prolong_add(L.taps, C.eu, eu);
    prolong_add(L.taps, C.ev, ev);
    for (int i = 0; i < p.post_smooth; ++i)
      gauss_seidel_sweep(L.sys, eu, ev, gu, gv, true, S, false);
  }

 private:
  static void split_system(const FlowSystem& s, FlowSystem& o) {
    o.width = s.width;
    o.height = s.height;
    o.alpha2 = s.alpha2;
    o.beta2 = s.beta2;
    o.s1 = s.s1;
    o.s2 = s.s2;
    o.gamma = s.gamma;
    o.odd_borders = s.odd_borders;
    o.advection = s.advection;
    for (auto [src, dst] : {std::pair{&s.p11, &o.p11},
                            {&s.p12, &o.p12},
                            {&s.p22, &o.p22},
                            {&s.fu, &o.fu},
                            {&s.fv, &o.fv},
                            {&s.a, &o.a},
                            {&s.b, &o.b}})
      if (!src->empty()) to_split(*src, *dst);
  }

  static void coarsen(const FlowSystem& fine, FlowSystem& c) {
    c.alpha2 = fine.alpha2;
    c.beta2 = fine.beta2;
    c.s1 = fine.s1 * 0.5f;
    c.s2 = fine.s2 * 0.25f;
    c.gamma = fine.gamma;
    c.odd_borders = fine.odd_borders;
    c.advection = fine.advection;
    restrict_cells(fine.p11, c.p11);
    restrict_cells(fine.p12, c.p12);
    restrict_cells(fine.p22, c.p22);
    if (fine.advection) restrict_cells(fine.a, c.a), restrict_cells(fine.b, c.b);
    c.width = c.p11.width();
    c.height = c.p11.height();
    ensure_size(c.fu, c.width, c.height);
    ensure_size(c.fv, c.width, c.height);
  }
};

SolveStats solve_jacobi(const FlowSystem& s, Field& u, Field& v, double epsilon, int max_sweeps) {
  check_shape(s, u, v);
  Field un(s.width, s.height), vn(s.width, s.height);
  SolveStats st;
  while (st.sweeps < max_sweeps) {
    st.last_change = jacobi_sweep(s, u, v, un, vn);
    ++st.sweeps;
    std::swap(u, un);
    std::swap(v, vn);
    if (!(st.last_change < 1e6)) diverged("Jacobi", st.sweeps, st.last_change);
    if (st.last_change < epsilon) break;
  }
  return st;
}

SolveStats solve_gauss_seidel(const FlowSystem& s, Field& u, Field& v, double epsilon,
                              int max_sweeps) {
  check_shape(s, u, v);
  SolveStats st;
  while (st.sweeps < max_sweeps) {
    st.last_change = gauss_seidel_sweep(s, u, v);
    ++st.sweeps;
    if (!(st.last_change < 1e6)) diverged("Gauss-Seidel", st.sweeps, st.last_change);
    if (st.last_change < epsilon) break;
  }
  return st;
}

namespace {

// Plain V-cycles on the split (u, v).
SolveStats stationary(const MultigridParams& p, MultigridWorkspace& ws) {
  const FlowSystem& s = ws.levels[0].sys;
  SolveStats st;
  while (st.cycles < p.max_cycles) {
    ws.pu = ws.u;
    ws.pv = ws.v;
    ws.vcycle(0, ws.u, ws.v, s.fu, s.fv, p, true);
    ++st.cycles;
    std::uint32_t c = 0;
    for (std::size_t i = 0; i < ws.u.size(); ++i)
      c = std::max({c, abs_bits(ws.u.data()[i] - ws.pu.data()[i]),
                    abs_bits(ws.v.data()[i] - ws.pv.data()[i])});
    st.last_change = std::bit_cast<float>(c);
    if (!(st.last_change < 1e6)) diverged("multigrid", st.cycles, st.last_change);
    if (st.last_change < p.epsilon) break;
  }
  return st;
}

// Conjugate gradients on A z = f from the split (u, v), preconditioned by one V-cycle.
SolveStats conjugate_gradients(const MultigridParams& p, MultigridWorkspace& ws) {
  const FlowSystem& s = ws.levels[0].sys;
  constexpr FlowLayout S = FlowLayout::Split;
  for (Field* f : {&ws.pu, &ws.pv, &ws.qu, &ws.qv, &ws.ru, &ws.rv, &ws.du, &ws.dv})
    ensure_size(*f, s.width, s.height);
  Field &u = ws.u, &v = ws.v;
  SolveStats st;
  flow_operator(s, u, v, &s.fu, &s.fv, ws.ru, ws.rv, S);
  ws.work += 1;
  ws.vcycle(0, ws.du, ws.dv, ws.ru, ws.rv, p, false);
  ++st.cycles;
  double rho = cg_dot(ws.ru, ws.du, ws.rv, ws.dv);
  // rho = r·Mr and pq = p·Ap are >= 0 in exact arithmetic (A and the V-cycle M are symmetric
  // positive semi-definite). Once the residual is at float rounding level they are rounding
  // noise of either sign (measured on an 8x8 residual layer of the waterfall clip: rho0
  // 4.3e-5, then rho -4.2e-12): that is convergence. A sign flip at a size that is not
  // negligible next to rho0 is a real breakdown.
  const double rho0 = rho, noise = 1e-4 * std::abs(rho0);
  ws.pu = ws.du;
  ws.pv = ws.dv;
  while (rho != 0) {
    if (!(rho > 0) && std::abs(rho) <= noise) break;
    flow_operator(s, ws.pu, ws.pv, nullptr, nullptr, ws.qu, ws.qv, S);
    ws.work += 1;
    const double pq = cg_dot(ws.pu, ws.qu, ws.pv, ws.qv);
    if (!(pq > 0) && std::abs(rho) <= noise) break;
    if (!(pq > 0) || !(rho > 0)) diverged("conjugate-gradient", st.cycles, pq);
    const float alpha = float(rho / pq);
    st.last_change = cg_step(alpha, ws.pu, ws.pv, ws.qu, ws.qv, u, v, ws.ru, ws.rv);
    if (!(st.last_change < 1e6)) diverged("conjugate-gradient", st.cycles, st.last_change);
    if (st.last_change < p.epsilon || st.cycles >= p.max_cycles) break;
    ws.vcycle(0, ws.du, ws.dv, ws.ru, ws.rv, p, false);
    ++st.cycles;
    const double rho_new = cg_dot(ws.ru, ws.du, ws.rv, ws.dv);
    const float beta = float(rho_new / rho);
    rho = rho_new;
    cg_direction(beta, ws.du, ws.dv, ws.pu, ws.pv);
  }
  return st;
}

}  // namespace

SolveStats solve_multigrid(const FlowSystem& s, Field& u, Field& v, const MultigridParams& p,
                           MultigridWorkspace* workspace) {
  check_shape(s, u, v);
  ScopedThreadBuffer<MultigridWorkspace> buffer;
  MultigridWorkspace& ws = workspace ? *workspace : buffer.get();
  ws.build(s, p);
  ws.work = 0;
  to_split(u, ws.u);
  to_split(v, ws.v);
  SolveStats st = p.krylov ? conjugate_gradients(p, ws) : stationary(p, ws);
  from_split(ws.u, u);
  from_split(ws.v, v);
  st.sweeps = int(std::ceil(ws.work));
  return st;
}

}  // namespace wc
