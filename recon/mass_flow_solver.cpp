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

// Position of column x in a split row of width w.
inline int split_pos(int x, int w) {
  return (x & 1) ? (w + 1) / 2 + x / 2 : x / 2;
}

// Average of each 2x2 cell (a missing last row / column repeats the one before), split layout.
void restrict_cells(const Field& f, Field& c) {
  const int w = f.width(), h = f.height(), cw = (w + 1) / 2, ch = (h + 1) / 2;
  ensure_size(c, cw, ch);
  for (int j = 0; j < ch; ++j) {
    const float *r0 = f.row(2 * j), *r1 = f.row(std::min(2 * j + 1, h - 1));
    float* o = c.row(j);
    for (int i = 0; i < cw; ++i) {
      const int q0 = split_pos(2 * i, w), q1 = split_pos(std::min(2 * i + 1, w - 1), w);
      o[split_pos(i, cw)] = 0.25f * (r0[q0] + r0[q1] + r1[q0] + r1[q1]);
    }
  }
}

// Bilinear taps of fine index i (position q) on a coarse axis of n cells: coarse coordinate
// i/2 - 1/4 (cell centres), clamped; i0, i1 are coarse positions.
struct Tap {
  int i0, i1;
  float w0, w1;
};
std::vector<Tap> taps(int fine, int coarse, bool split) {
  std::vector<Tap> t(static_cast<std::size_t>(fine));
  for (int i = 0; i < fine; ++i) {
    const float x = std::clamp(0.5f * float(i) - 0.25f, 0.0f, float(coarse - 1));
    const int i0 = std::min(int(x), coarse - 1), i1 = std::min(i0 + 1, coarse - 1);
    const float w1 = x - float(i0);
    const int q = split ? split_pos(i, fine) : i;
    t[std::size_t(q)] = {split ? split_pos(i0, coarse) : i0, split ? split_pos(i1, coarse) : i1,
                         1.0f - w1, w1};
  }
  return t;
}

// The row taps inverted for the restriction c = Pᵀ f: coarse position c gathers w[k] f[q[k]]
// for k < n, in increasing q (the order a scatter over q would add them, so the sums are the
// same floats); a gather has no store-to-load chains and runs ~2x faster than the scatter.
struct Gather {
  static constexpr int kMax = 8;
  int n = 0;
  int q[kMax];
  float w[kMax];
};
std::vector<Gather> invert_taps(const std::vector<Tap>& t, int coarse) {
  std::vector<Gather> g(static_cast<std::size_t>(coarse));
  const auto add = [&](int c, int q, float w) {
    Gather& e = g[std::size_t(c)];
    if (e.n == Gather::kMax) throw Error("internal: multigrid restriction with too many taps");
    e.q[e.n] = q;
    e.w[e.n] = w;
    ++e.n;
  };
  for (std::size_t q = 0; q < t.size(); ++q) {
    add(t[q].i0, int(q), t[q].w0);
    add(t[q].i1, int(q), t[q].w1);
  }
  return g;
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
  std::vector<Tap> tx, ty;
  std::vector<Gather> gx;  // tx inverted: the fine positions each coarse position gathers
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
      L.tx = taps(w, (w + 1) / 2, true);
      L.gx = invert_taps(L.tx, (w + 1) / 2);
      L.ty = taps(h, (h + 1) / 2, false);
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
    for (int i = 0; i < p.pre_smooth; ++i) gauss_seidel_sweep(L.sys, eu, ev, gu, gv, false, S);
    flow_operator(L.sys, eu, ev, &gu, &gv, L.ru, L.rv, S);
    work += L.weight * (p.pre_smooth + p.post_smooth + 1);
    MultigridLevel& C = levels[l + 1];
    restrict_transpose(L, L.ru, C.gu);
    restrict_transpose(L, L.rv, C.gv);
    vcycle(l + 1, C.eu, C.ev, C.gu, C.gv, p, false);
    prolong_add(L, C.eu, eu);
    prolong_add(L, C.ev, ev);
    for (int i = 0; i < p.post_smooth; ++i) gauss_seidel_sweep(L.sys, eu, ev, gu, gv, true, S);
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

  // c = Pᵀ f / 4 (P: bilinear prolongation from the coarser level).
  static void restrict_transpose(MultigridLevel& L, const Field& f, Field& c) {
    const int w = f.width(), h = f.height(), cw = L.tmp.width(), ch = (h + 1) / 2;
    // Coarse column i (natural) gathers the fine columns 2i-1..2i+2 with weights ¼ ¾ ¾ ¼; away
    // from the borders (1 <= i <= (w-3)/2) that is written out, in the gather's order (fine
    // positions increasing: even columns 2i, 2i+2, then odd 2i-1, 2i+1), so the sums are the
    // same floats, and the loops over even and odd i vectorise. The border columns gather.
    const int ne = (w + 1) / 2, cne = (cw + 1) / 2, lo = 1, hi = (w - 3) / 2;
    const int je0 = (lo + 1) / 2, je1 = hi >= 0 ? hi / 2 + 1 : 0;  // even i = 2j interior
    const int jo0 = 0, jo1 = hi >= 1 ? (hi - 1) / 2 + 1 : 0;       // odd i = 2j + 1 interior
    solver_rows(0, h, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        const float* __restrict in = f.row(y);
        const float* __restrict od = in + ne;
        float* __restrict t = L.tmp.row(y);
        for (int i = 0; i < cw; ++i) {
          if (i >= lo && i <= hi) continue;
          const int p = split_pos(i, cw);
          const Gather& g = L.gx[std::size_t(p)];
          float sum = 0.0f;
          for (int k = 0; k < g.n; ++k) sum += g.w[k] * in[g.q[k]];
          t[p] = sum;
        }
        for (int j = je0; j < je1; ++j) {
          const int i = 2 * j;
          t[j] = 0.75f * in[i] + 0.25f * in[i + 1] + 0.25f * od[i - 1] + 0.75f * od[i];
        }
        for (int j = jo0; j < jo1; ++j) {
          const int i = 2 * j + 1;
          t[cne + j] = 0.75f * in[i] + 0.25f * in[i + 1] + 0.25f * od[i - 1] + 0.75f * od[i];
        }
      }
    });
    solver_rows(0, ch, [&](int j0, int j1) {
      for (int j = j0; j < j1; ++j) {
        float* o = c.row(j);
        std::fill(o, o + cw, 0.0f);
        for (int y = std::max(2 * j - 1, 0); y <= std::min(2 * j + 2, h - 1); ++y) {
          const Tap& k = L.ty[std::size_t(y)];
          const float wy = 0.25f * ((k.i0 == j ? k.w0 : 0.0f) + (k.i1 == j ? k.w1 : 0.0f));
          if (wy == 0.0f) continue;
          const float* t = L.tmp.row(y);
          for (int i = 0; i < cw; ++i) o[i] += wy * t[i];
        }
      }
    });
  }

  // fine += P coarse.
  static void prolong_add(const MultigridLevel& L, const Field& coarse, Field& fine) {
    const int w = fine.width(), cw = coarse.width();
    solver_rows(0, fine.height(), [&](int y0, int y1) {
      std::vector<float> row(static_cast<std::size_t>(cw));
      for (int y = y0; y < y1; ++y) {
        const Tap& k = L.ty[std::size_t(y)];
        const float *c0 = coarse.row(k.i0), *c1 = coarse.row(k.i1);
        for (int i = 0; i < cw; ++i) row[std::size_t(i)] = k.w0 * c0[i] + k.w1 * c1[i];
        add_prolonged_row(L.tx, row.data(), cw, fine.row(y), w);
      }
    });
  }

  // o += the row taps of `row` (coarse, split layout) at every fine position. Away from the
  // borders the taps follow the half-pixel pattern: natural fine columns 4k..4k+3 read the
  // coarse columns 2k-1..2k+2, i.e. the split halves E (even) and O (odd) at k-1, k, k+1,
  // with the weights 0.25 and 0.75 (the taps' own 1 - w1 and w1): written out so the loop
  // vectorises, the same floats in the same order; the border columns use the taps.
  static void add_prolonged_row(const std::vector<Tap>& tx, const float* __restrict row, int cw,
                                float* __restrict o, int w) {
    const auto by_taps = [&](int i) {
      const Tap& t = tx[std::size_t(split_pos(i, w))];
      o[split_pos(i, w)] += t.w0 * row[std::size_t(t.i0)] + t.w1 * row[std::size_t(t.i1)];
    };
    // Interior groups k: 1 <= k, fine 4k + 3 < w and coarse 2k + 2 <= cw - 1 (no clamping).
    const int k1 = cw >= 3 ? std::min((cw - 3) / 2, (w - 4) / 4) : 0;
    if (k1 < 1) {
      for (int i = 0; i < w; ++i) by_taps(i);
      return;
    }
    const int ne = (w + 1) / 2, cne = (cw + 1) / 2;
    const float* __restrict E = row;
    const float* __restrict O = row + cne;
    float* __restrict oe = o;       // fine even columns 2m at m
    float* __restrict oo = o + ne;  // fine odd columns 2m + 1 at m
    for (int i = 0; i < 4; ++i) by_taps(i);
    for (int k = 1; k <= k1; ++k) {
      oe[2 * k] += 0.25f * O[k - 1] + 0.75f * E[k];      // fine 4k
      oe[2 * k + 1] += 0.25f * E[k] + 0.75f * O[k];      // fine 4k + 2
      oo[2 * k] += 0.75f * E[k] + 0.25f * O[k];          // fine 4k + 1
      oo[2 * k + 1] += 0.75f * O[k] + 0.25f * E[k + 1];  // fine 4k + 3
    }
    for (int i = 4 * (k1 + 1); i < w; ++i) by_taps(i);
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
