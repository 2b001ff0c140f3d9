// Velocity fields constrained by shallow-water mass conservation (thesis Section 3.3-3.4,
// eqs. 3.10-3.40, Appendix B), read as ../shared/docs/method.md.
#pragma once
#include "core/field.h"

namespace wc {

enum class FlowSolverKind {
  Jacobi,  // the thesis's iteration: every pixel reads the previous sweep; stop at epsilon
  Fast     // a faster solver reaching the same minimiser (see mass_flow_solver.cpp)
};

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
};

struct FlowResult {
  Field u, v;               // pixels per frame
  int iterations = 0;       // sweeps (or equivalent work units) used
  double last_change = 0;   // largest change of the last sweep
};

// Velocity between frames t and t+1. e0, e1: brightness (may be empty when
// params.brightness is false); h0, h1: normalised SFS heights. warm: optional initial guess.
FlowResult solve_mass_flow(const Field& e0, const Field& e1, const Field& h0, const Field& h1,
                           const MassFlowParams& params, const FlowResult* warm = nullptr);

// Eq. 3.40 (with the advection term when params.advection, stepped semi-Lagrangian/upwind):
// heights at t+1 from heights at t and the velocity. Works on depth d = H0 + h internally.
Field rebuild_height_step(const Field& h, const Field& u, const Field& v,
                          const MassFlowParams& params);

// Eq. 3.46: mean absolute difference.
double height_error(const Field& sfs, const Field& model);

}  // namespace wc
