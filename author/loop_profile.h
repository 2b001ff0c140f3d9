// The blend of a loop's seam (Section 4.3), frame by frame: how far each blended frame has
// gone from the end block A to the start block B (its profile theta, 0 -> 1 over the K blended
// frames), and the blended frame itself, spatially variance-preserving as eqs. 4.3-4.5 ask.
//
// The thesis blends (1 - alpha) A + alpha B at alpha = i/K and rescales it about its mean to
// sigma = (1 - alpha) sigma_A + alpha sigma_B. With the statistics of the two frames (their
// spatial means, sigmas and correlation rho), that rescaled blend lies on the arc from A to B
// of angle Phi = acos(rho); the rescaling makes it move fastest in the middle of the arc
// (up to 1 / cos(Phi / 2) times the chord D(A, B) / K a frame), which on water whose blended
// frames are unrelated (rho <= 0) is a step through the seam up to 1.8x an ordinary one.
// Here the blended frame is the spherical interpolation of the normalised frames at the
// fraction theta of the arc (so its direction turns at a constant rate), scaled to
// sigma = (1 - theta) sigma_A + theta sigma_B about the mean (1 - theta) m_A + theta m_B: the
// same spread as the thesis asks, and the profile theta_1..theta_{K-1} chosen so that the
// largest step through the seam (mean |difference| of the heights from the last plain frame
// A_0 through the blended frames to B_K) is as small as it can be.
#pragma once
#include <vector>

#include "core/patch_source.h"

namespace wc {

// Spatial statistics of one channel of a blended pair: means, variances and covariance.
struct PairStats {
  double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
};

// A blended frame's channel is ca (A - m_A) + cb (B - m_B) + mu.
struct BlendCoefficients {
  double ca = 1, cb = 0, mu = 0;
};

// The variance-preserving blend at fraction theta of the arc from A to B. Degenerate pairs (a
// flat frame, A and B parallel or opposite) use the thesis blend at alpha = theta (rescale
// capped at 8, as the spatial blend).
BlendCoefficients loop_blend_coefficients(const PairStats& s, double theta);

// theta_0..theta_K (theta_0 = 0: the last plain frame A_0 = source frame T - K; theta_K = 1:
// the last output frame, source frame K) for the loop over all of src with overlap K: the
// minimax profile of the height steps: each step's RMS is a quadratic form in the blend's
// coefficients over the inner products of the frames, taken in a pass over the heights of the
// 2K + 1 frames involved (four held at a time), weighed by its mean |dh| / RMS; the minimax
// over a chain by dynamic programming on 200 levels of theta; three rounds, each re-measured by
// a pass. Never worse (in the measured mean |dh|) than the uniform theta_i = i/K, which it
// returns where it cannot do better.
std::vector<double> loop_blend_profile(const PatchSource& src, int K);

}  // namespace wc
