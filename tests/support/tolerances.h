// Tolerances shared by several tests, each with the reason for its size. The shell tests read
// the numbers from this file too (tests/cli/lib.bash: tolerance NAME), so a claim is checked
// with one figure everywhere.
#pragma once

namespace wc::test_support {

// "Mean ED (eq. 3.46) of the advection method <= the basic method's" (thesis Figure 3.11),
// as a relative slack: advection <= basic * (1 + kAdvectionVsBasicSlack). This is a measured
// claim (the two methods minimise different energies), not one true by construction. The slack
// covers only the numerics: both velocity solves are float and stop at a step of 1e-3
// px/frame, and a velocity error δ moves a rebuilt height by about |∇h| δ, i.e. the ED by a
// relative 1e-3 at most for the clips' gradients (docs/recon.md §4: the fast solver ends
// 0.001 px RMS from the minimiser). Every real clip passes by 14 % or more (docs/recon.md §5),
// so a slack of 0.1 % cannot hide a real inversion.
inline constexpr double kAdvectionVsBasicSlack = 1e-3;

// "The damping-corrected blend has the target temporal standard deviation (thesis eq. 4.3)
// at every overlap pixel": exact by algebra (eqs. 4.4-4.5 rescale the linear blend about its
// mean by target / sigma_blend, with sigma_blend from the same frames), so the only error is
// float rounding: the frames are float (relative 6e-8 a value) and the statistics are shifted
// double sums, so sigma_out / target - 1 is ~1e-6 on real water. 1e-3 is a relative bound with
// room for the per-pixel weights' float rounding; an uncorrected blend is off by 10-30 %.
// (Pixels where the blend nearly cancels are limited to an 8x gain, author/blend.cpp; the tests
// pick water where that does not happen and check it.)
inline constexpr double kDampingCorrectionSlack = 1e-3;

}  // namespace wc::test_support
