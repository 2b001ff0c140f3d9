// Nakajima et al.'s continuity-constrained flow in 2D, read as the variational problem
//   min ∫ (Ex u + Ey v + Et)² + α² (|∇u|² + |∇v|²) + γ² (u_x + v_y)² dx dy.
// Euler–Lagrange (thesis eqs. 3.19–3.22 with w_z = 0, β = γ):
//   Ex (Ex u + Ey v + Et) − α² ∇²u − γ² (u_xx + v_yx) = 0,
//   Ey (Ex u + Ey v + Et) − α² ∇²v − γ² (u_xy + v_yy) = 0.
// With ∇²u ≈ ū − u (3.23, 3.25: Horn–Schunck's scale absorbed into α), the second differences
// u_xx ≈ u(x−1) + u(x+1) − 2u = 2(ũ − u) (3.29; the thesis's 3.27 takes half of it, which
// turns the penalty into ¼u_x² + ¼v_y² + u_x v_y, not a divergence: docs/recon_flow.md) and
// the mixed differences 3.31–3.32, the per-pixel system is 3.35–3.36 without the w_z terms,
//   (Ex² + α² + 2γ²) u + Ex Ey v = α² ū + γ² (2ũ + v_yx) − Ex Et,
//   Ex Ey u + (Ey² + α² + 2γ²) v = α² v̄ + γ² (2ṽ + u_xy) − Ey Et,
// solved per pixel in closed form (as 3.38–3.39) inside an SOR sweep (solve_flow_system in
// recon/horn_schunck.cpp). The momentum part of Nakajima et al. is not modelled (see
// docs/recon_flow.md). Optionally coarse-to-fine with warping, exactly as horn_schunck.
#include "recon/nakajima.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "recon/horn_schunck.h"

namespace wc {

namespace {

HornSchunckParams as_horn_schunck(const NakajimaParams& p) {
  HornSchunckParams h;
  h.alpha = p.alpha;
  h.scales = p.scales;
  h.zoom = p.zoom;
  h.warps = p.warps;
  h.epsilon = p.epsilon;
  h.max_iterations = p.max_iterations;
  h.cold_start_iterations = p.max_iterations;
  h.omega = p.omega;
  h.presmoothing = p.presmoothing;
  h.interpolation = p.interpolation;
  return h;
}

}  // namespace

void validate(const NakajimaParams& p) {
  validate(as_horn_schunck(p));
  if (!(p.gamma >= 0.0f) || !std::isfinite(p.gamma))
    throw UsageError("--gamma must be >= 0 (got " + std::to_string(p.gamma) + ")");
}

FlowField nakajima_flow(const Field& e0, const Field& e1, const NakajimaParams& params) {
  validate(params);
  return horn_schunck_with_divergence(e0, e1, as_horn_schunck(params), params.gamma);
}

}  // namespace wc
