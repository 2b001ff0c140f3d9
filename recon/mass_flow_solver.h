// The linear system behind the mass-conserving flow (thesis eqs. 3.35-3.37 and the extension
// of Section 3.4, re-derived in docs/recon_mass.md) and its solvers: the thesis's Jacobi
// iteration (eqs. 3.38-3.39 at every pixel, every pixel reading the previous sweep) and a
// multigrid solver (V-cycles, four-colour Gauss-Seidel smoothing, coarse levels by
// rediscretisation, a dense solve on the coarsest) that reaches the same solution.
//
// At pixel p the system reads, with ū, v̄ (eqs. 3.25-3.26), ũ, ṽ (3.29-3.30), v_yx, u_xy
// (3.31-3.32: Dx of Dy v, Dy of Dx u), Dx, Dy central differences and q = a·u + b·v:
//   M(p) [u v]ᵀ = α² s2 [ū, v̄] + β² s2 [γ ũ + v_yx, γ ṽ + u_xy]
//                 + β² s1 [Dx q − a (Dx u + Dy v), Dy q − b (Dx u + Dy v)] + [fu, fv]
//   M(p) = (α² + γ β²) s2 I + P(p),   P = E Eᵀ + β² (a, b)ᵀ (a, b),   E = (Ex, Ey).
// Velocities past the border copy the nearest pixel (thesis, after eq. 3.34); with odd_borders
// the outer differences of the mass residual (Dx of Dy v and of q, Dy of Dx u and of q) take
// the value past the border as minus the border value, i.e. they are -Dxᵀ, -Dyᵀ, and the system
// is symmetric: the gradient of the energy of docs/recon_mass.md. γ = 2 (energy) or 1 (the
// thesis's eq. 3.27). s1 = 1/H and s2 = 1/H² scale the first and second differences on a level
// whose pixels are H fine pixels wide (s1 = s2 = 1 on the image itself), so velocities are in
// fine pixels on every level.
#pragma once
#include "core/field.h"
#include "recon/mass_flow.h"

namespace wc {

struct FlowSystem {
  int width = 0, height = 0;
  float alpha2 = 1.0f, beta2 = 1.0f;  // α², β²
  float s1 = 1.0f, s2 = 1.0f;         // 1/H and 1/H² of this level
  float gamma = 2.0f;                 // weight of ũ - u: 2 (energy) or 1 (thesis)
  bool odd_borders = true;            // adjoint differences of the mass residual at the border
  bool advection = false;             // the a, b terms are present
  Field p11, p12, p22;                // the pointwise matrix P
  Field a, b;                         // h_x / d, h_y / d (empty without advection)
  Field fu, fv;                       // the constant right-hand side
};

// The system of solve_mass_flow for frames t, t+1 (built in mass_flow.cpp): d = max(H0 + h0,
// min_depth); c = (h1 - h0)/d; with advection a = Dx h0 / d, b = Dy h0 / d; with brightness
// Ex, Ey, Et of eqs. 3.11-3.13. fu = -Ex Et + β² (Dx c - a c), fv = -Ey Et + β² (Dy c - b c).
FlowSystem build_flow_system(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                             const MassFlowParams& params);
// The same into s, reusing its storage when the size matches.
void build_flow_system(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                       const MassFlowParams& params, FlowSystem& s);

// One Jacobi sweep (eqs. 3.38-3.39 generalised): (u_out, v_out) = M⁻¹ (f + N(u, v)). Returns
// the largest |change| of a component.
double jacobi_sweep(const FlowSystem& s, const Field& u, const Field& v, Field& u_out,
                    Field& v_out);

// One Gauss-Seidel sweep in place, four colours (x mod 2, y mod 2): no two pixels of a colour
// are neighbours in the 3x3 stencil, so each colour is updated in parallel. Returns the
// largest |change|.
double gauss_seidel_sweep(const FlowSystem& s, Field& u, Field& v);

// Residual of the system: r = f + N(u, v) - M (u, v).
void flow_residual(const FlowSystem& s, const Field& u, const Field& v, Field& ru, Field& rv);

// The building blocks of the multigrid solver, for A z = g with any right-hand side g, in
// either row layout. Split: each row holds its even columns, then its odd columns, so one
// colour of a row is contiguous and the Gauss-Seidel update vectorises; every field of the
// system and the velocities must then be in that layout (to_split / from_split).
enum class FlowLayout { Natural, Split };
void to_split(const Field& in, Field& out);
void from_split(const Field& in, Field& out);
// Gauss-Seidel sweep for A z = g (colours backwards when reverse); returns the largest change
// (0 without `change`: not formed, in the split layout). zero: z is 0 on entry (the first
// colour's update is then M⁻¹ g, taken without the stencil: the same floats).
float gauss_seidel_sweep(const FlowSystem& s, Field& u, Field& v, const Field& gu, const Field& gv,
                         bool reverse, FlowLayout layout, bool change = true, bool zero = false);
// out = g - A z, or out = A z when gu and gv are null.
void flow_operator(const FlowSystem& s, const Field& u, const Field& v, const Field* gu,
                   const Field* gv, Field& out_u, Field& out_v, FlowLayout layout);

struct SolveStats {
  int sweeps = 0;          // Jacobi / Gauss-Seidel sweeps, or fine-level work units
  int cycles = 0;          // multigrid V-cycles
  double last_change = 0;  // largest change of the last sweep / cycle
};

// Jacobi from (u, v) until the largest change of a sweep is below epsilon or max_sweeps.
// Throws wc::Error when the iteration diverges.
SolveStats solve_jacobi(const FlowSystem& s, Field& u, Field& v, double epsilon, int max_sweeps);

// Four-colour Gauss-Seidel sweeps from (u, v) until a sweep changes less than epsilon.
SolveStats solve_gauss_seidel(const FlowSystem& s, Field& u, Field& v, double epsilon,
                              int max_sweeps);

struct MultigridParams {
  int pre_smooth = 1, post_smooth = 1;  // Gauss-Seidel sweeps before / after the correction
  int coarsest_pixels = 64;             // coarsen while a level has more pixels than this
  double epsilon = 0.001;               // stop when an iteration changes u, v by less than this
  int max_cycles = 100;
  // V-cycles as the preconditioner of conjugate gradients (needs the symmetric system of the
  // energy discretisation); false: plain V-cycles.
  bool krylov = true;
};

// Buffers of the level hierarchy, kept between solves of the same size.
class MultigridWorkspace;

// Multigrid from (u, v) (workspace: null for this thread's buffer): conjugate gradients
// preconditioned by one symmetric V-cycle (forward colour order before the correction, reverse
// after, restriction = prolongationᵀ / 4), or plain V-cycles, until an iteration changes u, v by
// less than epsilon. sweeps counts fine-level work: each level's sweeps and residuals weighted by
// its share of the fine pixels. Throws wc::Error when the iteration diverges.
SolveStats solve_multigrid(const FlowSystem& s, Field& u, Field& v, const MultigridParams& p,
                           MultigridWorkspace* workspace = nullptr);

}  // namespace wc
