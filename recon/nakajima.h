// Continuity-constrained optical flow in 2D after Nakajima et al. (the thesis's second
// baseline, Section 2.3.2 and 3.6): Horn–Schunck plus a penalty on the 2D divergence,
//   E(u, v) = ∫ (Ex u + Ey v + Et)² + α² (|∇u|² + |∇v|²) + γ² (u_x + v_y)² dx dy,
// solved through the thesis's Euler–Lagrange equations 3.21–3.22 with w_z = 0 (β = γ),
// discretised as 3.35–3.36 with full second differences. The reading and its derivation are
// in docs/recon_flow.md.
#pragma once
#include "core/field.h"
#include "core/flo_io.h"
#include "recon/warp.h"

namespace wc {

// Defaults: the thesis baseline, one linearisation at a single scale (cube derivatives,
// eqs. 3.11–3.13) solved tightly from zero. Weights in the same 0..255 image units as
// HornSchunckParams (the thesis's α = β = 1 for brightness in [0,1] is α = γ = 255 here).
struct NakajimaParams {
  float alpha = 7.0f;  // smoothness weight
  float gamma = 7.0f;  // continuity (divergence) weight, >= 0
  int scales = 1;      // 1 = single scale; 0 = coarse-to-fine as horn_schunck (auto levels)
  float zoom = 0.5f;
  int warps = 1;              // linearisations per scale
  float epsilon = 1e-4f;      // stop when the RMS change of a sweep is below this (pixels)
  int max_iterations = 2000;  // SOR sweeps per linearisation
  float omega = 1.9f;         // SOR relaxation, in (0, 2)
  float presmoothing = 0.0f;  // Gaussian σ on both frames (inputs are usually low-passed)
  Interpolation interpolation = Interpolation::Bicubic;
};

// Flow from e0 to e1 (brightness in [0,1], same size), pixels per frame. Throws UsageError
// for bad parameters (naming them), Error for frames of different sizes.
FlowField nakajima_flow(const Field& e0, const Field& e1, const NakajimaParams& params);

// Rejects bad parameters with a UsageError naming them.
void validate(const NakajimaParams& params);

}  // namespace wc
