// Mass-conserving velocity between two frames (thesis Sections 3.1, 3.3, 3.4, Appendix B, read
// as ../shared/docs/method.md):
//   - brightness derivatives Ex, Ey, Et from the 2x2x2 cube (eqs. 3.11-3.13);
//   - w_z = (h(t+1) - h(t)) / d(t) (eq. 3.17) with depth d = max(H0 + h, min_depth);
//   - the extension's w_z = (h_t + h_x u + h_y v) / d (eq. 3.41), central differences, with the
//     h_x/d, h_y/d terms inside the per-pixel system (Euler-Lagrange equations of
//     α²|∇u|² + β²(u_x + v_y + w_z)², derived in docs/recon_mass.md), not lagged;
//   - the per-pixel 2x2 system (eqs. 3.35-3.37) and its closed form (eqs. 3.38-3.39);
//   - solved by Jacobi (the thesis) or multigrid (recon/mass_flow_solver.cpp).
#include "recon/mass_flow.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/field_buffer.h"
#include "core/thread_buffer.h"
#include "recon/derivatives.h"
#include "recon/mass_flow_solver.h"
#include "recon/solve_rows.h"

namespace wc {

// The interior loops below write only to their own rows: no iteration reads what another
// writes, which the compiler cannot prove for the many row pointers.
#if defined(__clang__)
#define WC_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define WC_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define WC_INDEPENDENT_ITERATIONS
#endif

BrightnessDerivatives brightness_derivatives(const Field& e0, const Field& e1) {
  if (e0.empty() || !e0.same_size(e1))
    throw Error("mass flow: the two brightness frames must be non-empty and the same size");
  BrightnessDerivatives d;
  cube_derivative_fields(e0, e1, d.ex, d.ey, d.et);
  return d;
}

PixelVelocity closed_form_update(const PixelTerms& t, float alpha, float beta) {
  const double a2 = double(alpha) * alpha, b2 = double(beta) * beta, s = a2 + b2;
  const double ex = t.ex, ey = t.ey, et = t.et;
  const double ru = t.utilde + t.vyx + t.wzx, rv = t.vtilde + t.uxy + t.wzy;
  const double den = s * (ex * ex + ey * ey + s);
  // Eq. 3.38.
  const double u = (b2 * ((ey * ey + s) * ru - ex * ey * rv) +
                    a2 * (t.ubar * (ey * ey + s) - ex * ey * t.vbar) - s * ex * et) /
                   den;
  // Eq. 3.39.
  const double v = (b2 * ((ex * ex + s) * rv - ex * ey * ru) +
                    a2 * (t.vbar * (ex * ex + s) - ex * ey * t.ubar) - s * ey * et) /
                   den;
  return {float(u), float(v)};
}

namespace {

void check_params(const MassFlowParams& p) {
  auto bad = [](const std::string& name, double value) {
    throw Error("mass flow: parameter " + name + " = " + std::to_string(value) +
                " is out of range");
  };
  if (!(p.alpha > 0)) bad("alpha", p.alpha);
  if (!(p.beta >= 0)) bad("beta", p.beta);
  if (!(p.epsilon > 0)) bad("epsilon", p.epsilon);
  if (p.max_iterations < 1) bad("max_iterations", p.max_iterations);
  if (!(p.base_depth > 0)) bad("base_depth", p.base_depth);
  if (!(p.min_depth > 0)) bad("min_depth", p.min_depth);
}

// P and f at pixel x of row y (pass 2 of build_flow_system). w_zx, w_zy are the differences
// of the field w_z = c (method.md), adjoint at the border for the energy discretisation: sl,
// sr, su, sd are -1 there. Edge: x may be a border column (clamped neighbours, signs).
template <bool Adv, bool Bright, bool Edge>
[[gnu::always_inline]] inline void system_at(FlowSystem& s, const float* __restrict pc,
                                             const float* __restrict cu, const float* __restrict cd,
                                             const float* a0, const float* b0, const float* a1,
                                             const float* b1, int x, int w, int y, float su,
                                             float sd, bool energy) {
  const float b2 = s.beta2;
  const int xm = Edge ? std::max(x - 1, 0) : x - 1, xp = Edge ? std::min(x + 1, w - 1) : x + 1;
  const float sl = Edge && energy && x == 0 ? -1.0f : 1.0f;
  const float sr = Edge && energy && x == w - 1 ? -1.0f : 1.0f;
  float fu = b2 * 0.5f * (sr * pc[xp] - sl * pc[xm]);
  float fv = b2 * 0.5f * (sd * cd[x] - su * cu[x]);
  float p11 = 0, p12 = 0, p22 = 0;
  if constexpr (Adv) {
    const float a = s.a.row(y)[x], b = s.b.row(y)[x];
    p11 += b2 * a * a;
    p12 += b2 * a * b;
    p22 += b2 * b * b;
    fu -= b2 * a * pc[x];
    fv -= b2 * b * pc[x];
  }
  if constexpr (Bright) {
    // Eqs. 3.11-3.13 on the cube x..x+1, y..y+1, t..t+1.
    const auto [ex, ey, et] = cube_derivatives_at(a0, b0, a1, b1, x, xp);
    p11 += ex * ex;
    p12 += ex * ey;
    p22 += ey * ey;
    fu -= ex * et;
    fv -= ey * et;
  }
  s.p11.row(y)[x] = p11;
  s.p12.row(y)[x] = p12;
  s.p22.row(y)[x] = p22;
  s.fu.row(y)[x] = fu;
  s.fv.row(y)[x] = fv;
}

// Row y of pass 2: the border columns with their clamps and signs, the interior columns
// without (a factor 1 is exact, so these are the same floats) in a loop that vectorises.
template <bool Adv, bool Bright>
void system_row(FlowSystem& s, const Field& c, const Field& e0, const Field& e1, int y,
                bool energy) {
  const int w = s.width, h = s.height;
  const float *pc = c.row(y), *cu = c.row(std::max(y - 1, 0)), *cd = c.row(std::min(y + 1, h - 1));
  const float su = energy && y == 0 ? -1.0f : 1.0f, sd = energy && y == h - 1 ? -1.0f : 1.0f;
  const int yp = std::min(y + 1, h - 1);
  const float *a0 = nullptr, *b0 = nullptr, *a1 = nullptr, *b1 = nullptr;
  if constexpr (Bright) a0 = e0.row(y), b0 = e0.row(yp), a1 = e1.row(y), b1 = e1.row(yp);
  system_at<Adv, Bright, true>(s, pc, cu, cd, a0, b0, a1, b1, 0, w, y, su, sd, energy);
  WC_INDEPENDENT_ITERATIONS
  for (int x = 1; x < w - 1; ++x)
    system_at<Adv, Bright, false>(s, pc, cu, cd, a0, b0, a1, b1, x, w, y, su, sd, energy);
  if (w > 1)
    system_at<Adv, Bright, true>(s, pc, cu, cd, a0, b0, a1, b1, w - 1, w, y, su, sd, energy);
}

}  // namespace

FlowSystem build_flow_system(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                             const MassFlowParams& params) {
  FlowSystem s;
  build_flow_system(e0, e1, h0, h1, params, s);
  return s;
}

void build_flow_system(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                       const MassFlowParams& params, FlowSystem& s) {
  check_params(params);
  if (h0.empty() || !h0.same_size(h1))
    throw Error("mass flow: the two height frames must be non-empty and the same size");
  if (params.brightness && (!e0.same_size(h0) || !e1.same_size(h0)))
    throw Error("mass flow: the brightness frames must have the heights' size");
  const int w = h0.width(), h = h0.height();
  const float b2 = params.beta * params.beta, base = params.base_depth, dmin = params.min_depth;
  const bool energy = params.discretisation == FlowDiscretisation::Energy;
  s.width = w;
  s.height = h;
  s.alpha2 = params.alpha * params.alpha;
  s.beta2 = b2;
  s.advection = params.advection;
  s.gamma = energy ? 2.0f : 1.0f;
  s.odd_borders = energy;
  for (Field* f : {&s.p11, &s.p12, &s.p22, &s.fu, &s.fv}) ensure_size(*f, w, h);
  if (params.advection) {
    ensure_size(s.a, w, h);
    ensure_size(s.b, w, h);
  } else {
    s.a = Field();
    s.b = Field();
  }

  // Pass 1: c = h_t / d (w_z of eq. 3.17, the constant part of eq. 3.41), d = max(H0 + h0,
  // min_depth); with advection a = Dx h0 / d, b = Dy h0 / d.
  ScopedThreadBuffer<Field> c_buffer;  // taken here: the workers below use the caller's
  Field& c = c_buffer.get();
  ensure_size(c, w, h);
  solver_rows(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float *r0 = h0.row(y), *r1 = h1.row(y);
      const float *up = h0.row(std::max(y - 1, 0)), *dn = h0.row(std::min(y + 1, h - 1));
      float* pc = c.row(y);
      for (int x = 0; x < w; ++x) {
        const float inv_d = 1.0f / std::max(base + r0[x], dmin);
        pc[x] = (r1[x] - r0[x]) * inv_d;
        if (params.advection) {
          s.a(x, y) = central_dx_at(r0, x, w) * inv_d;
          s.b(x, y) = central_dy_at(up, dn, x) * inv_d;
        }
      }
    }
  });
  // Pass 2: P and f (system_row).
  const Field none;
  const Field &ea = params.brightness ? e0 : none, &eb = params.brightness ? e1 : none;
  solver_rows(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      if (params.advection)
        params.brightness ? system_row<true, true>(s, c, ea, eb, y, energy)
                          : system_row<true, false>(s, c, ea, eb, y, energy);
      else
        params.brightness ? system_row<false, true>(s, c, ea, eb, y, energy)
                          : system_row<false, false>(s, c, ea, eb, y, energy);
    }
  });
}

// ---------------------------------------------------------------------------------------
// The per-pixel equations (recon/mass_flow_solver.h) and their point iterations.

namespace {

// Row pointers around row y (rows y-1, y, y+1, clamped to the grid).
struct Rows3 {
  const float *m, *c, *p;
};
Rows3 rows3(const Field& f, int y) {
  return {f.row(std::max(y - 1, 0)), f.row(y), f.row(std::min(y + 1, f.height() - 1))};
}

// Everything one row's update reads; g (the right-hand side) is null for zero. st, sb: the
// sign of the row above / below in the outer differences of the mass residual (-1 where that
// row is the clamped row itself and the borders are odd).
struct RowView {
  Rows3 u, v, a, b;
  const float *p11, *p12, *p22, *gu, *gv;
  float st, sb;
};
RowView row_view(const FlowSystem& s, const Field& u, const Field& v, const Field* gu,
                 const Field* gv, int y) {
  const bool odd = s.odd_borders;
  RowView r{rows3(u, y),
            rows3(v, y),
            {},
            {},
            s.p11.row(y),
            s.p12.row(y),
            s.p22.row(y),
            gu ? gu->row(y) : nullptr,
            gv ? gv->row(y) : nullptr,
            odd && y == 0 ? -1.0f : 1.0f,
            odd && y == s.height - 1 ? -1.0f : 1.0f};
  if (s.advection) r.a = rows3(s.a, y), r.b = rows3(s.b, y);
  return r;
}

struct Weights {
  float ka, kb, kd, diag;  // α² s2, β² s2, β² s1, (α² + γ β²) s2
  float gamma;
  bool odd;
};
Weights weights(const FlowSystem& s) {
  return {s.alpha2 * s.s2, s.beta2 * s.s2, s.beta2 * s.s1, (s.alpha2 + s.gamma * s.beta2) * s.s2,
          s.gamma,         s.odd_borders};
}

// g + N(u, v) at row position i, its left / right neighbours at positions iw / ie (the same
// position where the neighbour lies past the border: only when Edge).
template <bool Adv, bool G, bool Edge>
[[gnu::always_inline]] inline void rhs_at(const Weights& k, const RowView& r, int iw, int i, int ie,
                                          float& ru, float& rv) {
  const Rows3 &u = r.u, &v = r.v;
  const float uw = u.c[iw], ue = u.c[ie], un = u.m[i], us = u.p[i];
  const float vw = v.c[iw], ve = v.c[ie], vn = v.m[i], vs = v.p[i];
  // Eqs. 3.25-3.26: 1/6 axial, 1/12 diagonal.
  const float ubar =
      (uw + ue + un + us) * (1.0f / 6) + (u.m[iw] + u.m[ie] + u.p[iw] + u.p[ie]) * (1.0f / 12);
  const float vbar =
      (vw + ve + vn + vs) * (1.0f / 6) + (v.m[iw] + v.m[ie] + v.p[iw] + v.p[ie]) * (1.0f / 12);
  // Eqs. 3.29-3.30.
  const float utilde = 0.5f * (uw + ue), vtilde = 0.5f * (vn + vs);
  // Signs of the outer difference of the mass residual's terms: -1 past an odd border.
  const float sl = Edge && k.odd && iw == i ? -1.0f : 1.0f;
  const float sr = Edge && k.odd && ie == i ? -1.0f : 1.0f;
  // Eqs. 3.31-3.32 as Dx of Dy v and Dy of Dx u (row p is y+1).
  const float vyx = 0.25f * (sr * (v.p[ie] - v.m[ie]) - sl * (v.p[iw] - v.m[iw]));
  const float uxy = 0.25f * (r.sb * (u.p[ie] - u.p[iw]) - r.st * (u.m[ie] - u.m[iw]));
  ru = k.ka * ubar + k.kb * (k.gamma * utilde + vyx);
  rv = k.ka * vbar + k.kb * (k.gamma * vtilde + uxy);
  if constexpr (G) {
    ru += r.gu[i];
    rv += r.gv[i];
  }
  if constexpr (Adv) {
    // w_zx, w_zy of the (u, v)-dependent part q = a u + b v of eq. 3.41, and -a, -b times the
    // residual's divergence (the Euler-Lagrange terms of docs/recon_mass.md).
    const Rows3 &a = r.a, &b = r.b;
    const float qx =
        0.5f * (sr * (a.c[ie] * ue + b.c[ie] * ve) - sl * (a.c[iw] * uw + b.c[iw] * vw));
    const float qy =
        0.5f * (r.sb * (a.p[i] * us + b.p[i] * vs) - r.st * (a.m[i] * un + b.m[i] * vn));
    const float div = 0.5f * (ue - uw + vs - vn);
    ru += k.kd * (qx - a.c[i] * div);
    rv += k.kd * (qy - b.c[i] * div);
  }
}

// The 2x2 solve M⁻¹ (ru, rv), M = diag I + P (Cramer's rule: eqs. 3.38-3.39 in the basic case).
[[gnu::always_inline]] inline void solve_at(const Weights& k, const RowView& r, int i, float ru,
                                            float rv, float& u, float& v) {
  const float m11 = k.diag + r.p11[i], m12 = r.p12[i], m22 = k.diag + r.p22[i];
  const float inv = 1.0f / (m11 * m22 - m12 * m12);
  u = (m22 * ru - m12 * rv) * inv;
  v = (m11 * rv - m12 * ru) * inv;
}

// |d| as ordered bits (non-negative floats order as their bit patterns; NaN sorts above ∞),
// so max reductions vectorise.
inline std::uint32_t abs_bits(float d) {
  return std::bit_cast<std::uint32_t>(d) & 0x7fffffffu;
}

// g + N(u, v) at the columns x ≡ parity (mod 2) of the row (parity -1: every column) into
// (tu, tv)[i - first], i the column's position: x in the natural layout; x/2 for even x and
// ceil(w/2) + x/2 for odd x in the split layout. Border columns clamp; the interior loops do
// not and vectorise (not inlined, so the restrict qualifiers hold).
template <bool Adv, bool G, FlowLayout L>
[[gnu::noinline]] void rhs_columns(const Weights k, const RowView r, int w, int parity, int first,
                                   float* __restrict tu, float* __restrict tv) {
  // k and r are copies: locals no store can reach, which keeps the loops' alias checks few.
  const int ne = (w + 1) / 2;
  auto pos = [&](int x) { return L == FlowLayout::Natural ? x : (x & 1) ? ne + x / 2 : x / 2; };
  auto edge = [&](int x) {
    const int i = pos(x);
    rhs_at<Adv, G, true>(k, r, x > 0 ? pos(x - 1) : i, i, x < w - 1 ? pos(x + 1) : i, tu[i - first],
                         tv[i - first]);
  };
  for (int p = 0; p < 2; ++p) {
    if (parity >= 0 && p != parity) continue;
    // Columns x = 2j + p, j < n; the interior ones (1 <= x <= w - 2) are j0 <= j < j1.
    const int n = p ? w / 2 : ne;
    const int j0 = std::min(p ? 0 : 1, n);
    const int j1 = std::min(std::max(j0, w - 2 - p >= 0 ? (w - 2 - p) / 2 + 1 : 0), n);
    for (int j = 0; j < j0; ++j) edge(2 * j + p);
    if constexpr (L == FlowLayout::Natural) {
      WC_INDEPENDENT_ITERATIONS
      for (int j = j0; j < j1; ++j) {
        const int x = 2 * j + p;
        rhs_at<Adv, G, false>(k, r, x - 1, x, x + 1, tu[x - first], tv[x - first]);
      }
    } else if (p == 0) {
      WC_INDEPENDENT_ITERATIONS
      for (int j = j0; j < j1; ++j)
        rhs_at<Adv, G, false>(k, r, ne + j - 1, j, ne + j, tu[j - first], tv[j - first]);
    } else {
      WC_INDEPENDENT_ITERATIONS
      for (int j = j0; j < j1; ++j)
        rhs_at<Adv, G, false>(k, r, j, ne + j, j + 1, tu[ne + j - first], tv[ne + j - first]);
    }
    for (int j = j1; j < n; ++j) edge(2 * j + p);
  }
}

// Row buffers of one parallel chunk.
struct RowBuffers {
  std::vector<float> u, v;
  explicit RowBuffers(int w) : u(std::size_t(w)), v(std::size_t(w)) {}
};

template <bool Adv>
float jacobi_rows(const FlowSystem& s, const Field& u, const Field& v, Field& uo, Field& vo, int y0,
                  int y1) {
  const Weights k = weights(s);
  RowBuffers t(s.width);
  std::uint32_t change = 0;
  for (int y = y0; y < y1; ++y) {
    const RowView r = row_view(s, u, v, &s.fu, &s.fv, y);
    rhs_columns<Adv, true, FlowLayout::Natural>(k, r, s.width, -1, 0, t.u.data(), t.v.data());
    float *ou = uo.row(y), *ov = vo.row(y);
    WC_INDEPENDENT_ITERATIONS
    for (int x = 0; x < s.width; ++x) {
      float nu, nv;
      solve_at(k, r, x, t.u[std::size_t(x)], t.v[std::size_t(x)], nu, nv);
      change = std::max(change, std::max(abs_bits(nu - r.u.c[x]), abs_bits(nv - r.v.c[x])));
      ou[x] = nu;
      ov[x] = nv;
    }
  }
  return std::bit_cast<float>(change);
}

// A Gauss-Seidel sweep for A z = g: rows of one parity in parallel, each row's even then odd
// columns (the colour order (0,0), (1,0), (0,1), (1,1)); reverse runs the colours backwards.
// Without Change the largest change is not formed (0 is returned): the multigrid's smoothing
// does not read it, and it cost a load, a subtraction and a maximum per unknown. With zero
// (z = 0 on entry) the first colour's neighbours are all zero, and g + N(0) is g + 0 to the
// bit (every term of N is a product of a finite weight and +-0, and +0 + -0 = +0): not formed.
template <bool Adv, FlowLayout L, bool Change>
float gauss_seidel_t(const FlowSystem& s, Field& u, Field& v, const Field& gu, const Field& gv,
                     bool reverse, bool zero) {
  const Weights k = weights(s);
  const int w = s.width, h = s.height, ne = (w + 1) / 2;
  std::vector<std::uint32_t> row_change(Change ? std::size_t(h) : 0, 0);
  for (int phase = 0; phase < 2; ++phase) {
    const int cy = reverse ? 1 - phase : phase;
    solver_rows(0, (h - cy + 1) / 2, [&](int i0, int i1) {
      RowBuffers t(w);
      for (int n = i0; n < i1; ++n) {
        const int y = 2 * n + cy;
        const RowView r = row_view(s, u, v, &gu, &gv, y);
        float *pu = u.row(y), *pv = v.row(y);
        std::uint32_t change = 0;
        for (int pass = 0; pass < 2; ++pass) {
          const int parity = reverse ? 1 - pass : pass;
          // Positions of the colour: contiguous in the split layout, every other in natural.
          const bool split = L == FlowLayout::Split;
          const int first = split ? (parity ? ne : 0) : parity;
          const int end = split ? (parity ? w : ne) : w, step = split ? 1 : 2;
          const int off = split ? first : 0;
          if (zero && phase == 0 && pass == 0) {
            for (int i = first; i < end; i += step) {
              t.u[std::size_t(i - off)] = r.gu[i] + 0.0f;
              t.v[std::size_t(i - off)] = r.gv[i] + 0.0f;
            }
          } else {
            rhs_columns<Adv, true, L>(k, r, w, parity, off, t.u.data(), t.v.data());
          }
          WC_INDEPENDENT_ITERATIONS
          for (int i = first; i < end; i += step) {
            float nu, nv;
            solve_at(k, r, i, t.u[std::size_t(i - off)], t.v[std::size_t(i - off)], nu, nv);
            if constexpr (Change)
              change = std::max(change, std::max(abs_bits(nu - pu[i]), abs_bits(nv - pv[i])));
            pu[i] = nu;
            pv[i] = nv;
          }
        }
        if constexpr (Change) row_change[std::size_t(y)] = change;
      }
    });
  }
  if constexpr (!Change) return 0.0f;
  return std::bit_cast<float>(*std::max_element(row_change.begin(), row_change.end()));
}

// out = g - A z (G) or out = A z (!G).
template <bool Adv, bool G, FlowLayout L>
void operator_t(const FlowSystem& s, const Field& u, const Field& v, const Field* gu,
                const Field* gv, Field& ou, Field& ov) {
  const Weights k = weights(s);
  solver_rows(0, s.height, [&](int y0, int y1) {
    RowBuffers t(s.width);
    for (int y = y0; y < y1; ++y) {
      const RowView r = row_view(s, u, v, gu, gv, y);
      rhs_columns<Adv, G, L>(k, r, s.width, -1, 0, t.u.data(), t.v.data());
      float *pu = ou.row(y), *pv = ov.row(y);
      WC_INDEPENDENT_ITERATIONS
      for (int i = 0; i < s.width; ++i) {
        const float uc = r.u.c[i], vc = r.v.c[i];
        const float au = (k.diag + r.p11[i]) * uc + r.p12[i] * vc;
        const float av = r.p12[i] * uc + (k.diag + r.p22[i]) * vc;
        pu[i] = G ? t.u[std::size_t(i)] - au : au - t.u[std::size_t(i)];
        pv[i] = G ? t.v[std::size_t(i)] - av : av - t.v[std::size_t(i)];
      }
    }
  });
}

void check_shape(const FlowSystem& s, const Field& u, const Field& v) {
  if (s.width < 1 || s.height < 1 || !s.p11.same_size(u) || !u.same_size(v))
    throw Error("mass flow solver: velocity fields do not match the system's size");
}

}  // namespace

double jacobi_sweep(const FlowSystem& s, const Field& u, const Field& v, Field& u_out,
                    Field& v_out) {
  check_shape(s, u, v);
  ensure_size(u_out, s.width, s.height);
  ensure_size(v_out, s.width, s.height);
  std::vector<float> chunk_change(std::size_t(s.height), 0.0f);
  solver_rows(0, s.height, [&](int y0, int y1) {
    chunk_change[std::size_t(y0)] = s.advection ? jacobi_rows<true>(s, u, v, u_out, v_out, y0, y1)
                                                : jacobi_rows<false>(s, u, v, u_out, v_out, y0, y1);
  });
  return *std::max_element(chunk_change.begin(), chunk_change.end());
}

float gauss_seidel_sweep(const FlowSystem& s, Field& u, Field& v, const Field& gu, const Field& gv,
                         bool reverse, FlowLayout layout, bool change, bool zero) {
  check_shape(s, u, v);
  constexpr FlowLayout N = FlowLayout::Natural, S = FlowLayout::Split;
  const bool a = s.advection;
  if (layout == S && !change)
    return a ? gauss_seidel_t<true, S, false>(s, u, v, gu, gv, reverse, zero)
             : gauss_seidel_t<false, S, false>(s, u, v, gu, gv, reverse, zero);
  if (layout == S)
    return a ? gauss_seidel_t<true, S, true>(s, u, v, gu, gv, reverse, zero)
             : gauss_seidel_t<false, S, true>(s, u, v, gu, gv, reverse, zero);
  return a ? gauss_seidel_t<true, N, true>(s, u, v, gu, gv, reverse, zero)
           : gauss_seidel_t<false, N, true>(s, u, v, gu, gv, reverse, zero);
}

double gauss_seidel_sweep(const FlowSystem& s, Field& u, Field& v) {
  return gauss_seidel_sweep(s, u, v, s.fu, s.fv, false, FlowLayout::Natural);
}

void flow_operator(const FlowSystem& s, const Field& u, const Field& v, const Field* gu,
                   const Field* gv, Field& out_u, Field& out_v, FlowLayout layout) {
  check_shape(s, u, v);
  ensure_size(out_u, s.width, s.height);
  ensure_size(out_v, s.width, s.height);
  constexpr FlowLayout N = FlowLayout::Natural, S = FlowLayout::Split;
  const bool g = gu && gv, a = s.advection, split = layout == S;
  if (g) {
    if (a)
      split ? operator_t<true, true, S>(s, u, v, gu, gv, out_u, out_v)
            : operator_t<true, true, N>(s, u, v, gu, gv, out_u, out_v);
    else
      split ? operator_t<false, true, S>(s, u, v, gu, gv, out_u, out_v)
            : operator_t<false, true, N>(s, u, v, gu, gv, out_u, out_v);
  } else {
    if (a)
      split ? operator_t<true, false, S>(s, u, v, gu, gv, out_u, out_v)
            : operator_t<true, false, N>(s, u, v, gu, gv, out_u, out_v);
    else
      split ? operator_t<false, false, S>(s, u, v, gu, gv, out_u, out_v)
            : operator_t<false, false, N>(s, u, v, gu, gv, out_u, out_v);
  }
}

void flow_residual(const FlowSystem& s, const Field& u, const Field& v, Field& ru, Field& rv) {
  flow_operator(s, u, v, &s.fu, &s.fv, ru, rv, FlowLayout::Natural);
}

void to_split(const Field& in, Field& out) {
  const int w = in.width(), ne = (w + 1) / 2;
  ensure_size(out, w, in.height());
  for (int y = 0; y < in.height(); ++y) {
    const float* r = in.row(y);
    float* o = out.row(y);
    for (int j = 0; j < ne; ++j) o[j] = r[2 * j];
    for (int j = 0; j < w / 2; ++j) o[ne + j] = r[2 * j + 1];
  }
}

void from_split(const Field& in, Field& out) {
  const int w = in.width(), ne = (w + 1) / 2;
  ensure_size(out, w, in.height());
  for (int y = 0; y < in.height(); ++y) {
    const float* r = in.row(y);
    float* o = out.row(y);
    for (int j = 0; j < ne; ++j) o[2 * j] = r[j];
    for (int j = 0; j < w / 2; ++j) o[2 * j + 1] = r[ne + j];
  }
}

namespace {
constexpr float kFastStepFactor = 10.0f;
}  // namespace

FlowResult solve_mass_flow(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                           const MassFlowParams& params, const FlowResult* warm) {
  FlowResult r;
  solve_mass_flow(e0, e1, h0, h1, params, warm, r);
  return r;
}

void solve_mass_flow(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                     const MassFlowParams& params, const FlowResult* warm, FlowResult& r) {
  if (warm == &r) throw Error("internal: mass flow warm-started from its own output");
  ScopedThreadBuffer<FlowSystem> buffer;  // storage reused by the frames of a clip
  FlowSystem& s = buffer.get();
  build_flow_system(e0, e1, h0, h1, params, s);
  if (warm && warm->u.same_size(h0) && warm->v.same_size(h0)) {
    r.u = warm->u;
    r.v = warm->v;
  } else {
    ensure_size(r.u, s.width, s.height);
    ensure_size(r.v, s.width, s.height);
    r.u.fill(0.0f);
    r.v.fill(0.0f);
  }
  SolveStats st;
  if (params.solver == FlowSolverKind::Jacobi) {
    st = solve_jacobi(s, r.u, r.v, params.epsilon, params.max_iterations);
  } else {
    MultigridParams mg;
    // The stopping rule of the fast solver: a preconditioned CG step below 10 epsilon. One
    // CG iteration contracts the error ~4x (docs/recon_mass.md), so its step bounds the
    // remaining error (~step / 3): stopping at 0.01 leaves ~0.003 px/frame, near the float
    // floor of ~1e-3 of this system and >100x closer to the minimiser than the thesis's
    // Jacobi stopped at epsilon (whose change per sweep says nothing of its error: 0.7 px
    // RMS on the pot); MassFlowSolvers.FastIsCloserToTheMinimiserThanThesisJacobi checks it.
    mg.epsilon = kFastStepFactor * params.epsilon;
    mg.max_cycles = std::min(params.max_iterations, 200);
    mg.krylov = params.discretisation == FlowDiscretisation::Energy;
    st = solve_multigrid(s, r.u, r.v, mg);
  }
  r.iterations = st.sweeps;
  r.cycles = st.cycles;
  r.last_change = st.last_change;
}

}  // namespace wc
