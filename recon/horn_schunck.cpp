// Horn–Schunck optical flow (Horn & Schunck 1981; thesis eqs. 3.10–3.15, 3.23–3.26) and its
// coarse-to-fine form with warping (Meinhardt-Llopis, Sánchez & Kondermann, IPOL 2013).
//
// Energy (images in 0..255 units): ∫ (I2(x + w) − I1(x))² + α² (|∇u|² + |∇v|²) dx.
// Single scale (scales = 1): linearised with the 2×2×2 cube derivatives (3.11–3.13) of I1 and
// I2(x + w0), Ex (u − u0) + Ey (v − v0) + Et = 0 (3.10); one linearisation at w0 = 0 is the
// classic method, `warps` > 1 re-linearises around the current flow.
// Multi-scale: at each level of a Gaussian pyramid (zoom η, σ = 0.6·sqrt(1/η² − 1)), `warps`
// times: warp I2 by the current flow w0 (bicubic, with the interpolant's exact gradient),
// linearise
//   I2(x + w) ≈ I2w + ∇I2w·(w − w0)   →   a = I2x_w, b = I2y_w, c = I2w − a u0 − b v0 − I1,
// and solve the resulting Horn–Schunck system by SOR from w0 until the RMS change of a sweep
// is below ε or max_iterations (cold_start_iterations for the first linearisation, from zero
// flow); then bring the flow to the finer level (×1/η).
// Pixels displaced outside the image have no data term (smoothness fills them in).
//
// The solver (shared with Nakajima et al.) works on the Euler–Lagrange equations 3.21–3.22
// with w_z = 0 discretised as 3.35–3.36, except that u_xx, v_yy are the full second
// differences 2(ũ − u), 2(ṽ − v) (docs/recon_flow.md); γ = 0 is Horn–Schunck, whose per-pixel
// closed form is the classic update
//   u = ū − a (a ū + b v̄ + c) / (α² + a² + b²),  v = v̄ − b (a ū + b v̄ + c) / (α² + a² + b²).
#include "recon/horn_schunck.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "recon/derivatives.h"
#include "recon/image_pyramid.h"

namespace wc {

namespace {

// ---- Split rows ----------------------------------------------------------------------------
// In the solver, each row stores its even columns first, then its odd ones, so that one
// colour of a row is a contiguous, unit-stride (vectorisable) array.
struct SplitLayout {
  int w = 0, h = 0, ne = 0, no = 0;  // width, height, even and odd columns per row
  explicit SplitLayout(int width, int height)
      : w(width), h(height), ne((width + 1) / 2), no(width / 2) {}
  std::size_t index(int x, int y) const {
    return std::size_t(y) * std::size_t(w) + std::size_t((x & 1) ? ne + (x >> 1) : (x >> 1));
  }
};

void from_split(const float* in, const SplitLayout& L, Field& f) {
  for (int y = 0; y < L.h; ++y) {
    const float* e = in + std::size_t(y) * L.w;
    const float* o = e + L.ne;
    float* out = f.row(y);
    for (int k = 0; k < L.ne; ++k) out[2 * k] = e[k];
    for (int k = 0; k < L.no; ++k) out[2 * k + 1] = o[k];
  }
}

// Per-pixel constants of the closed-form update (3.38–3.39): with D = α² + 2γ² + a² + b²,
// p = a/√D, q = b/√D, s = c/√D and the smoothing target (m, n) (ū, v̄ for Horn–Schunck),
//   t = p m + q n + s,  u* = m − p t,  v* = n − q t,   u ← u + ω (u* − u).
struct Weights {
  float wa, wg, omega;  // α²/(α² + 2γ²), γ²/(α² + 2γ²), SOR factor
};

// The system in split rows, reused across warpings (no allocation once sized).
struct SplitSystem {
  SplitLayout L{0, 0};
  std::vector<float, AlignedAllocator<float>> u, v, p, q, s;
  std::vector<double> row_change;
  Weights w{1.0f, 0.0f, 1.0f};
};

// The relaxation of one pixel from its target (m, n); returns the squared change.
inline float relax(float m, float n, float p, float q, float s, float om, float& u, float& v) {
  const float t = p * m + q * n + s;
  const float du = om * (m - p * t - u), dv = om * (n - q * t - v);
  u += du;
  v += dv;
  return du * du + dv * dv;
}

// Interior pixels of one colour of a row: elements [k0, k1) of the half-row at u, v, whose
// neighbours (row r = 0 above, 1 same, 2 below) are l[r][k], c[r][k], r[r][k]. Reads only the
// other colours (and each element itself), so the iterations are independent (ivdep).
struct Neighbours {
  const float *l[3], *c[3], *r[3];
};

template <bool kDiv>
void relax_interior(int k0, int k1, float* u, float* v, const Neighbours& U, const Neighbours& V,
                    const float* p, const float* q, const float* s, const Weights& w,
                    float* change) {
  const float *ul0 = U.l[0], *uc0 = U.c[0], *ur0 = U.r[0], *ul1 = U.l[1], *ur1 = U.r[1];
  const float *ul2 = U.l[2], *uc2 = U.c[2], *ur2 = U.r[2];
  const float *vl0 = V.l[0], *vc0 = V.c[0], *vr0 = V.r[0], *vl1 = V.l[1], *vr1 = V.r[1];
  const float *vl2 = V.l[2], *vc2 = V.c[2], *vr2 = V.r[2];
  constexpr float k6 = 1.0f / 6.0f, k12 = 1.0f / 12.0f;
  const float wa = w.wa, wg = w.wg, om = w.omega;
#pragma GCC ivdep
  for (int k = k0; k < k1; ++k) {
    // Eqs. 3.25–3.26: axial neighbours 1/6, diagonal 1/12.
    const float ub =
        k6 * (ul1[k] + ur1[k] + uc0[k] + uc2[k]) + k12 * (ul0[k] + ur0[k] + ul2[k] + ur2[k]);
    const float vb =
        k6 * (vl1[k] + vr1[k] + vc0[k] + vc2[k]) + k12 * (vl0[k] + vr0[k] + vl2[k] + vr2[k]);
    float m = ub, n = vb;
    if constexpr (kDiv) {
      // 2ũ, 2ṽ (3.29–3.30) and the mixed differences 3.31–3.32 (row 0 is y − 1, row 2 y + 1).
      const float ut2 = ul1[k] + ur1[k];
      const float vt2 = vc0[k] + vc2[k];
      const float vyx = 0.25f * (vr2[k] + vl0[k] - vr0[k] - vl2[k]);
      const float uxy = 0.25f * (ur2[k] + ul0[k] - ur0[k] - ul2[k]);
      m = wa * ub + wg * (ut2 + vyx);
      n = wa * vb + wg * (vt2 + uxy);
    }
    float uk = u[k], vk = v[k];
    change[k] = relax(m, n, p[k], q[k], s[k], om, uk, vk);
    u[k] = uk;
    v[k] = vk;
  }
}

// A pixel on the image border (or of an image under 3 pixels across), in plain coordinates
// with neighbours clamped (3.25–3.26 and 3.29–3.30 copy the nearest pixel). The mixed terms
// are the exact adjoints of the clamped central differences, v_yx = −(D_xᵀ D_y v) and
// u_xy = −(D_yᵀ D_x u), so the coupling between u and v stays symmetric at the border (with
// the clamped stencil of 3.31–3.32 it is not, and SOR can diverge).
template <bool kDiv>
float relax_border_pixel(SplitSystem& S, int x, int y) {
  const SplitLayout& L = S.L;
  auto at = [&](const auto& f, int xi, int yi) {
    return f[L.index(std::clamp(xi, 0, L.w - 1), std::clamp(yi, 0, L.h - 1))];
  };
  auto avg = [&](const auto& f) {
    return (at(f, x - 1, y) + at(f, x + 1, y) + at(f, x, y - 1) + at(f, x, y + 1)) / 6.0f +
           (at(f, x - 1, y - 1) + at(f, x + 1, y - 1) + at(f, x - 1, y + 1) + at(f, x + 1, y + 1)) /
               12.0f;
  };
  float m = avg(S.u), n = avg(S.v);
  if constexpr (kDiv) {
    const float ut2 = at(S.u, x - 1, y) + at(S.u, x + 1, y);
    const float vt2 = at(S.v, x, y - 1) + at(S.v, x, y + 1);
    // g(x') = D_y v(x', y), f(y') = D_x u(x, y'): clamped central differences.
    auto g = [&](int xi) { return 0.5f * (at(S.v, xi, y + 1) - at(S.v, xi, y - 1)); };
    auto f = [&](int yi) { return 0.5f * (at(S.u, x + 1, yi) - at(S.u, x - 1, yi)); };
    auto adjoint = [](int i, int size, auto&& d) {  // −(Dᵀ d)(i) for clamped D
      if (size < 2) return 0.0f;
      if (i == 0) return 0.5f * (d(0) + d(1));
      if (i == size - 1) return -0.5f * (d(size - 2) + d(size - 1));
      return 0.5f * (d(i + 1) - d(i - 1));
    };
    const float vyx = adjoint(x, L.w, g), uxy = adjoint(y, L.h, f);
    m = S.w.wa * m + S.w.wg * (ut2 + vyx);
    n = S.w.wa * n + S.w.wg * (vt2 + uxy);
  }
  const std::size_t i = L.index(x, y);
  return relax(m, n, S.p[i], S.q[i], S.s[i], S.w.omega, S.u[i], S.v[i]);
}

// Sum of n floats in four independent lanes (vectorisable without reassociation flags).
double sum_of(const float* x, int n) {
  float lane[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  int k = 0;
  for (; k + 4 <= n; k += 4)
    for (int j = 0; j < 4; ++j) lane[j] += x[k + j];
  double sum = double(lane[0]) + lane[1] + lane[2] + lane[3];
  for (; k < n; ++k) sum += x[k];
  return sum;
}

// Row y: its even columns, then its odd ones; returns the sum of squared changes.
template <bool kDiv>
double relax_row(SplitSystem& S, int y, float* change) {
  const SplitLayout& L = S.L;
  double sum = 0;
  if (y == 0 || y == L.h - 1 || L.w < 3) {
    for (int x = 0; x < L.w; x += 2) sum += relax_border_pixel<kDiv>(S, x, y);
    for (int x = 1; x < L.w; x += 2) sum += relax_border_pixel<kDiv>(S, x, y);
    return sum;
  }
  const float *uE[3], *uO[3], *vE[3], *vO[3];
  for (int r = 0; r < 3; ++r) {
    uE[r] = S.u.data() + std::size_t(y - 1 + r) * L.w;
    uO[r] = uE[r] + L.ne;
    vE[r] = S.v.data() + std::size_t(y - 1 + r) * L.w;
    vO[r] = vE[r] + L.ne;
  }
  for (int odd = 0; odd < 2; ++odd) {
    // Interior columns: even x = 2k for k in [1, (W − 2)/2], odd x = 2k + 1 for k in
    // [0, (W − 3)/2]; left of even 2k is odd k − 1, right is odd k; left of odd 2k + 1 is
    // even k, right is even k + 1.
    Neighbours U, V;
    for (int r = 0; r < 3; ++r) {
      U.c[r] = odd ? uO[r] : uE[r];
      U.l[r] = odd ? uE[r] : uO[r] - 1;
      U.r[r] = odd ? uE[r] + 1 : uO[r];
      V.c[r] = odd ? vO[r] : vE[r];
      V.l[r] = odd ? vE[r] : vO[r] - 1;
      V.r[r] = odd ? vE[r] + 1 : vO[r];
    }
    const int k0 = odd ? 0 : 1, k1 = odd ? (L.w - 1) / 2 : (L.w - 2) / 2 + 1;
    const std::size_t off = std::size_t(y) * L.w + (odd ? L.ne : 0);
    relax_interior<kDiv>(k0, k1, S.u.data() + off, S.v.data() + off, U, V, S.p.data() + off,
                         S.q.data() + off, S.s.data() + off, S.w, change);
    sum += sum_of(change + k0, k1 - k0);
    if (!odd) sum += relax_border_pixel<kDiv>(S, 0, y);
    if ((L.w - 1) % 2 == odd) sum += relax_border_pixel<kDiv>(S, L.w - 1, y);
  }
  return sum;
}

// One SOR sweep: even rows, then odd rows (rows of one parity read only the other parity, so
// they run in parallel). Returns the RMS change of the sweep.
template <bool kDiv>
double sweep(SplitSystem& S) {
  std::vector<double>& row_change = S.row_change;
  const SplitLayout& L = S.L;
  const int grain = std::max(1, 16384 / std::max(1, L.w));
  for (int parity = 0; parity < 2; ++parity) {
    const int nrows = (L.h - parity + 1) / 2;
    parallel_for(
        0, nrows,
        [&](int i0, int i1) {
          std::vector<float> change(std::size_t(L.ne));
          for (int i = i0; i < i1; ++i) {
            const int y = 2 * i + parity;
            row_change[std::size_t(y)] = relax_row<kDiv>(S, y, change.data());
          }
        },
        grain);
  }
  double total = 0;
  for (double c : row_change) total += c;
  return std::sqrt(total / double(std::size_t(L.w) * L.h));
}

template <bool kDiv>
FlowSolverReport iterate(SplitSystem& S, const FlowSolverParams& P) {
  FlowSolverReport rep;
  while (rep.iterations < P.max_iterations) {
    rep.last_change = sweep<kDiv>(S);
    ++rep.iterations;
    if (rep.last_change < P.epsilon) break;
  }
  return rep;
}

void check_solver_params(const FlowSolverParams& p) {
  if (!(p.alpha > 0.0f) || !std::isfinite(p.alpha))
    throw UsageError("alpha must be a positive number (got " + std::to_string(p.alpha) + ")");
  if (!(p.gamma >= 0.0f) || !std::isfinite(p.gamma))
    throw UsageError("gamma must be >= 0 (got " + std::to_string(p.gamma) + ")");
  if (!(p.omega > 0.0f && p.omega < 2.0f))
    throw UsageError("SOR factor omega must lie in (0, 2) (got " + std::to_string(p.omega) + ")");
  if (!(p.epsilon >= 0.0f)) throw UsageError("epsilon must be >= 0");
  if (p.max_iterations < 1) throw UsageError("max iterations must be >= 1");
}

// Solves into the workspace S (sized on first use), then copies the flow back.
FlowSolverReport solve_with(SplitSystem& S, const BrightnessTerm& term, const FlowSolverParams& P,
                            Field& u, Field& v) {
  check_solver_params(P);
  const int w = term.a.width(), h = term.a.height();
  if (w == 0 || h == 0) throw Error("solve_flow_system: empty brightness term");
  if (!term.b.same_size(term.a) || !term.c.same_size(term.a))
    throw Error("solve_flow_system: brightness term fields differ in size");
  if (u.empty() && v.empty()) u = Field(w, h), v = Field(w, h);
  if (!u.same_size(term.a) || !v.same_size(term.a))
    throw Error("solve_flow_system: flow and brightness term differ in size");
  const std::size_t n = std::size_t(w) * h;
  S.L = SplitLayout(w, h);
  for (auto* buf : {&S.u, &S.v, &S.p, &S.q, &S.s}) buf->resize(n);
  S.row_change.assign(std::size_t(h), 0.0);
  const float a2 = P.alpha * P.alpha, g2 = P.gamma * P.gamma;
  S.w = Weights{a2 / (a2 + 2.0f * g2), g2 / (a2 + 2.0f * g2), P.omega};
  const SplitLayout& L = S.L;
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* ta = term.a.row(y);
      const float* tb = term.b.row(y);
      const float* tc = term.c.row(y);
      const float* ur = u.row(y);
      const float* vr = v.row(y);
      for (int x = 0; x < w; ++x) {
        const std::size_t i = L.index(x, y);
        const float a = ta[x], b = tb[x];
        const float r = 1.0f / std::sqrt(a2 + 2.0f * g2 + a * a + b * b);
        S.p[i] = a * r, S.q[i] = b * r, S.s[i] = tc[x] * r;
        S.u[i] = ur[x], S.v[i] = vr[x];
      }
    }
  });
  const FlowSolverReport rep = P.gamma > 0.0f ? iterate<true>(S, P) : iterate<false>(S, P);
  from_split(S.u.data(), L, u);
  from_split(S.v.data(), L, v);
  return rep;
}

Field scaled(const Field& f, float k) {
  Field out = f;
  for (std::size_t i = 0; i < out.size(); ++i) out.data()[i] *= k;
  return out;
}

// Sets c = c0 − a u0 − b v0 where the data term is kept, and a = b = c = 0 where `inside` is
// 0: the linearisation a (u − u0) + b (v − v0) + c0 around the current flow (u0, v0).
void linearise_around(BrightnessTerm& t, const Field& c0, const Field& inside,
                      const FlowField& flow) {
  const int w = t.a.width();
  parallel_for(0, t.a.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* a = t.a.row(y);
      float* b = t.b.row(y);
      float* c = t.c.row(y);
      const float* cr = c0.row(y);
      const float* in = inside.row(y);
      const float* u = flow.u.row(y);
      const float* v = flow.v.row(y);
      for (int x = 0; x < w; ++x) {
        const float keep = in[x];
        a[x] *= keep, b[x] *= keep;
        c[x] = keep * (cr[x] - a[x] * u[x] - b[x] * v[x]);
      }
    }
  });
}

// One level of the coarse-to-fine method: `warps` linearisations around the current flow w0,
// with a = I2x(x + w0), b = I2y(x + w0) the exact derivatives of the interpolated I2 (IPOL
// 2013 warps a finite-difference gradient instead: docs/recon_flow.md) and
// c0 = I2(x + w0) − I1(x).
// `first` is the stopping rule of the first linearisation (a cold start needs more sweeps).
void solve_level(const Field& i1, const Field& i2, const HornSchunckParams& P,
                 const FlowSolverParams& first, const FlowSolverParams& S, SplitSystem& ws,
                 FlowField& flow) {
  const int w = i1.width(), h = i1.height();
  BrightnessTerm t{Field(w, h), Field(w, h), Field(w, h)};
  Field i2w(w, h), inside(w, h);
  for (int k = 0; k < P.warps; ++k) {
    warp_with_gradient(i2, flow.u, flow.v, P.interpolation, i2w, t.a, t.b, &inside);
    for (std::size_t i = 0; i < i2w.size(); ++i) i2w.data()[i] -= i1.data()[i];
    linearise_around(t, i2w, inside, flow);
    solve_with(ws, t, k == 0 ? first : S, flow.u, flow.v);
  }
}

// The single-scale method: the cube derivatives (3.11–3.13) of I1 and I2(x + w0), linearised
// around w0; with one warping (w0 = 0) this is exactly Horn & Schunck (1981).
void solve_single_scale(const Field& i1, const Field& i2, const HornSchunckParams& P,
                        const FlowSolverParams& first, const FlowSolverParams& S, FlowField& flow) {
  const int w = i1.width(), h = i1.height();
  SplitSystem ws;
  Field i2w(w, h), inside(w, h);
  const Field* src[1] = {&i2};
  Field* dst[1] = {&i2w};
  for (int k = 0; k < P.warps; ++k) {
    warp_by_flow(src, dst, flow.u, flow.v, P.interpolation, &inside);
    BrightnessTerm t = cube_derivatives(i1, i2w);
    linearise_around(t, t.c, inside, flow);
    solve_with(ws, t, k == 0 ? first : S, flow.u, flow.v);
  }
}

}  // namespace

FlowSolverReport solve_flow_system(const BrightnessTerm& term, const FlowSolverParams& P, Field& u,
                                   Field& v) {
  SplitSystem S;
  return solve_with(S, term, P, u, v);
}

BrightnessTerm cube_derivatives(const Field& e0, const Field& e1) {
  if (!e0.same_size(e1) || e0.empty())
    throw Error("cube_derivatives: frames differ in size or are empty");
  BrightnessTerm t;
  cube_derivative_fields(e0, e1, t.a, t.b, t.c);  // 3.11-3.13
  return t;
}

void validate(const HornSchunckParams& p) {
  if (!(p.alpha > 0.0f) || !std::isfinite(p.alpha))
    throw UsageError("--alpha must be a positive number (got " + std::to_string(p.alpha) + ")");
  if (p.scales < 0)
    throw UsageError("--scales must be >= 1 (got " + std::to_string(p.scales) + ")");
  if (p.warps < 1) throw UsageError("--warps must be >= 1 (got " + std::to_string(p.warps) + ")");
  if (!(p.zoom > 0.0f && p.zoom < 1.0f))
    throw UsageError("zoom factor must lie in (0, 1) (got " + std::to_string(p.zoom) + ")");
  if (!(p.epsilon >= 0.0f)) throw UsageError("--epsilon must be >= 0");
  if (p.max_iterations < 1)
    throw UsageError("--iterations must be >= 1 (got " + std::to_string(p.max_iterations) + ")");
  if (p.cold_start_iterations < 1)
    throw UsageError("--cold-iterations must be >= 1 (got " +
                     std::to_string(p.cold_start_iterations) + ")");
  if (!(p.presmoothing >= 0.0f) || !std::isfinite(p.presmoothing))
    throw UsageError("--presmoothing must be >= 0");
  if (!(p.omega > 0.0f && p.omega < 2.0f))
    throw UsageError("--omega must lie in (0, 2) (got " + std::to_string(p.omega) + ")");
}

FlowField horn_schunck_with_divergence(const Field& frame1, const Field& frame2,
                                       const HornSchunckParams& P, float gamma) {
  validate(P);
  if (frame1.empty() || !frame1.same_size(frame2))
    throw Error("horn_schunck: frames are empty or differ in size (" + size_text(frame1) + " and " +
                size_text(frame2) + ")");
  const int w = frame1.width(), h = frame1.height();
  FlowSolverParams S;
  S.alpha = P.alpha;
  S.gamma = gamma;
  S.omega = P.omega;
  S.epsilon = P.epsilon;
  S.max_iterations = P.max_iterations;
  check_solver_params(S);
  FlowSolverParams cold = S;  // the first linearisation, from zero flow
  cold.max_iterations = std::max(P.max_iterations, P.cold_start_iterations);
  // Brightness in [0,1] → 0..255, the units of α; then the pre-smoothing.
  const Field i1 = gaussian_blur(scaled(frame1, 255.0f), P.presmoothing);
  const Field i2 = gaussian_blur(scaled(frame2, 255.0f), P.presmoothing);
  if (P.scales == 1) {
    FlowField flow{Field(w, h), Field(w, h)};
    solve_single_scale(i1, i2, P, cold, S, flow);
    return flow;
  }
  const auto sizes = pyramid_sizes(w, h, P.zoom, P.scales);
  std::vector<Field> p1{i1}, p2{i2};
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    p1.push_back(downsample(p1.back(), P.zoom, sizes[l].first, sizes[l].second));
    p2.push_back(downsample(p2.back(), P.zoom, sizes[l].first, sizes[l].second));
  }
  FlowField flow;
  SplitSystem ws;
  for (int l = int(sizes.size()) - 1; l >= 0; --l) {
    const auto [lw, lh] = sizes[std::size_t(l)];
    flow = flow.u.empty() ? FlowField{Field(lw, lh), Field(lw, lh)} : upsample_flow(flow, lw, lh);
    const bool coarsest = l == int(sizes.size()) - 1;
    solve_level(p1[std::size_t(l)], p2[std::size_t(l)], P, coarsest ? cold : S, S, ws, flow);
  }
  return flow;
}

FlowField horn_schunck(const Field& frame1, const Field& frame2, const HornSchunckParams& P) {
  return horn_schunck_with_divergence(frame1, frame2, P, 0.0f);
}

}  // namespace wc
