// Horn–Schunck optical flow: coarse-to-fine with warping by default (Meinhardt-Llopis,
// Sánchez & Kondermann, IPOL 2013); scales = 1 gives the single-scale method with the thesis's
// discretisation (eqs. 3.10–3.15, cube derivatives 3.11–3.13, local averages 3.25–3.26),
// re-linearised `warps` times; scales = 1, warps = 1 is the plain method of Horn & Schunck
// (1981) that the thesis compares against. The per-pixel solver is shared with Nakajima et
// al. (recon/nakajima.h). See docs/recon_flow.md.
#pragma once
#include "core/field.h"
#include "core/flo_io.h"
#include "recon/warp.h"

namespace wc {

struct HornSchunckParams {
  float alpha = 7.0f;       // smoothness (images in 0..255 units, as IPOL)
  int scales = 0;           // 0 = as many as the image allows (down to ~16 px); 1 = single-scale
  float zoom = 0.5f;        // scale factor between levels
  int warps = 10;           // linearisations per scale; scales = 1 with warps = 1 is HS 1981
  float epsilon = 1e-3f;    // inner-iteration stop: RMS change of a sweep below this (pixels)
  int max_iterations = 10;  // inner SOR sweeps per linearisation, each warm-started
  int cold_start_iterations = 1000;  // sweep cap of the first linearisation, from zero flow
                                     // (coarsest level; all of HS 1981 at scales = warps = 1)
  float omega = 1.8f;                // SOR relaxation factor, in (0, 2)
  float presmoothing = 0.8f;  // σ (pixels) of a Gaussian applied to both frames first; 0 = off
  Interpolation interpolation = Interpolation::Bicubic;  // warping of image 2
};

// Flow from frame1 to frame2 (brightness in [0,1], same size) in pixels. Throws UsageError
// for a bad parameter (alpha <= 0, warps < 1, ...), Error for frames of different sizes.
FlowField horn_schunck(const Field& frame1, const Field& frame2, const HornSchunckParams& p);

// The same method with the divergence penalty γ² (u_x + v_y)² of Nakajima et al. added to
// the energy (γ in the units of α; γ = 0 is horn_schunck). See recon/nakajima.h.
FlowField horn_schunck_with_divergence(const Field& frame1, const Field& frame2,
                                       const HornSchunckParams& p, float gamma);

// Rejects bad parameters with a UsageError naming them (used by the CLI before any work).
void validate(const HornSchunckParams& p);

// ---- The shared solver --------------------------------------------------------------------
// Brightness constancy linearised per pixel: a·u + b·v + c ≈ 0 (a, b, c the same size; all 0
// where a pixel has no data term).
struct BrightnessTerm {
  Field a, b, c;
};

struct FlowSolverParams {
  float alpha = 7.0f;     // smoothness weight α (in the units of a, b, c)
  float gamma = 0.0f;     // divergence weight γ (Nakajima et al.; 0 = Horn–Schunck)
  float omega = 1.9f;     // SOR relaxation
  float epsilon = 1e-4f;  // stop when the RMS change of a sweep is below this (pixels)
  int max_iterations = 150;
};

struct FlowSolverReport {
  int iterations = 0;
  double last_change = 0;  // RMS change of the last sweep
};

// Minimises, starting from (u, v) (a warm start; zero for a cold one), the discrete energy
//   ½Σ(a u + b v + c)² + α²·(Horn–Schunck smoothness, 3.23–3.26)
//     + γ²·[½Σ(Δx⁺u)² + ½Σ(Δy⁺v)² + Σ D_x u · D_y v]   (≈ ½γ²(u_x + v_y)², Nakajima et al.)
// (Δ⁺ forward differences inside the image, D central differences, borders copying the
// nearest pixel), whose per-pixel equations are (thesis eqs. 3.35–3.36 with w_z = 0, β = γ,
// the second differences u_xx = 2(ũ − u), v_yy = 2(ṽ − v) taken in full):
//   (a² + α² + 2γ²) u + a b v = α² ū + γ² (2ũ + v_yx) − a c
//   a b u + (b² + α² + 2γ²) v = α² v̄ + γ² (2ṽ + u_xy) − b c
// ū, v̄ the 1/6–1/12 averages (3.25–3.26), ũ, ṽ, u_xy, v_yx as 3.29–3.32 (at the border the
// mixed terms are the adjoints of the clamped differences, keeping the system symmetric). Each
// pixel's 2×2 system is solved in closed form (as 3.38–3.39), relaxed by ω (SOR) in a
// four-colour order (column and row parity), rows in parallel: deterministic for any thread
// count. The energy is convex for every α > 0, γ >= 0, so SOR converges for ω in (0, 2).
FlowSolverReport solve_flow_system(const BrightnessTerm& term, const FlowSolverParams& p, Field& u,
                                   Field& v);

// Brightness derivatives of the 2×2×2 cube (eqs. 3.11–3.13) between two frames, as the
// linearised term a = Ex, b = Ey, c = Et (the far cube faces clamp at the image border).
BrightnessTerm cube_derivatives(const Field& e0, const Field& e1);

}  // namespace wc
