// Velocity fields constrained by shallow-water mass conservation (thesis Section 3.3-3.4,
// eqs. 3.10-3.40, Appendix B), read as ../shared/docs/method.md.
#pragma once
#include "core/field.h"
#include "recon/derivatives.h"  // central_dx, central_dy (users of this header read them)

namespace wc {

enum class FlowSolverKind {
  Jacobi,  // the thesis's iteration: every pixel reads the previous sweep; stop at epsilon
  Fast     // a faster solver reaching the same minimiser (see mass_flow_solver.cpp)
};

// How eqs. 3.27-3.34 are discretised (docs/recon_mass.md):
//   Energy - the per-pixel equations are the exact gradient of one convex discrete energy: the
//            thesis's stencils in the interior with u_xx = 2(ũ - u) (the standard second
//            difference; eq. 3.27's ũ - u is half of it), and past the border the terms that
//            differentiate the mass residual (u_xy, v_yx, w_zx, w_zy) take the adjoint
//            (odd-reflected) difference. The default.
//   Thesis - eqs. 3.27-3.34 literally (u_xx = ũ - u, every neighbour past the border copied):
//            not the gradient of any convex energy, and its exact solution drifts (a spurious
//            push on the uniform velocity from the borders). For comparison with the thesis.
enum class FlowDiscretisation { Energy, Thesis };

struct MassFlowParams {
  float alpha = 1.0f;          // smoothness weight
  float beta = 1.0f;           // mass-conservation weight
  float epsilon = 0.001f;      // stop when the largest change of a sweep is below this
  int max_iterations = 20000;  // cap on sweeps
  float base_depth = 1.0f;     // H0: depth d = H0 + h, clamped away from 0
  float min_depth = 0.05f;     // d is clamped to at least this
  bool brightness = true;      // brightness-constancy term (basic method); off for the extension
  bool advection = false;      // advection terms in w_z (extension, eq. 3.41)
  FlowSolverKind solver = FlowSolverKind::Fast;
  FlowDiscretisation discretisation = FlowDiscretisation::Energy;
};

struct FlowResult {
  Field u, v;              // pixels per frame
  int iterations = 0;      // sweeps (or equivalent work units) used
  double last_change = 0;  // largest change of the last sweep
  int cycles = 0;          // multigrid V-cycles (Fast solver); 0 for Jacobi
};

// Velocity between frames t and t+1. e0, e1: brightness (may be empty when
// params.brightness is false); h0, h1: normalised SFS heights. warm: optional initial guess.
FlowResult solve_mass_flow(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                           const MassFlowParams& params, const FlowResult* warm = nullptr);
// The same into `out`, reusing its fields' storage when they have the frames' size (a clip's
// pairs then allocate nothing); warm must not be &out.
void solve_mass_flow(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                     const MassFlowParams& params, const FlowResult* warm, FlowResult& out);

// Eq. 3.40 (with the advection term when params.advection, stepped semi-Lagrangian/upwind):
// heights at t+1 from heights at t and the velocity. Works on depth d = H0 + h internally.
Field rebuild_height_step(const Field& h, const Field& u, const Field& v,
                          const MassFlowParams& params);
// The same into `out` (its storage reused at the same size; not one of h, u, v).
void rebuild_height_step(const Field& h, const Field& u, const Field& v,
                         const MassFlowParams& params, Field& out);

// Eq. 3.46: mean absolute difference.
double height_error(const Field& sfs, const Field& model);

// Brightness derivatives of eqs. 3.11-3.13 as fields (the stencil: recon/derivatives.h).
struct BrightnessDerivatives {
  Field ex, ey, et;
};
BrightnessDerivatives brightness_derivatives(const Field& e0, const Field& e1);

// The quantities of eq. 3.37 at one pixel, and its solution by the thesis's closed form
// (eqs. 3.38-3.39).
struct PixelTerms {
  float ex = 0, ey = 0, et = 0;
  float ubar = 0, vbar = 0, utilde = 0, vtilde = 0, uxy = 0, vyx = 0, wzx = 0, wzy = 0;
};
struct PixelVelocity {
  float u = 0, v = 0;
};
PixelVelocity closed_form_update(const PixelTerms& t, float alpha, float beta);

}  // namespace wc
