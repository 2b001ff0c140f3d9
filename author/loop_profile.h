// The blend of a loop's seam (Section 4.3), frame by frame: which frames of the end block A and
// the start block B each blended frame is made of, how far it has gone from A to B (its profile
// theta, 0 -> 1 over the K blended frames), and the blended frame itself, spatially
// variance-preserving as eqs. 4.3-4.5 ask.
//
// The thesis blends (1 - alpha) A_i + alpha B_i at alpha = i/K and rescales it about its mean
// to sigma = (1 - alpha) sigma_A + alpha sigma_B. With the statistics of the two frames (their
// spatial means, sigmas and correlation rho), that rescaled blend lies on the arc from A to B
// of angle Phi = acos(rho); the rescaling makes it move fastest in the middle of the arc (up to
// 1 / cos(Phi / 2) times the chord D(A, B) / K a frame). Here the blended frame is the spherical
// interpolation of the normalised frames at the fraction theta of the arc (so its direction
// turns at a constant rate), scaled to sigma = (1 - theta) sigma_A + theta sigma_B about the
// mean (1 - theta) m_A + theta m_B: the same spread as the thesis asks.
//
// Each step through the seam is then the blocks' own motion and the turn from A to B, nearly
// in quadrature (unrelated water: the motion does not point from A to B). Where the turn is
// large (the end and start frames unrelated, K small), the two together are a jump however
// theta is spread: the path from the last plain frame A_0 to B_K keeping the spread is at least
// the arc between them. So the blocks may also play slowed through the seam, at a speed v
// (v = 1: their own motion; v = 0: A_0 turning into B_K with the water held): blended frame i
// takes A at time v i of the end block and B at time K - v (K - i) of the start block (a
// fractional time is the same variance-preserving blend of the two neighbouring frames), so
// the seam still starts at A_0 and ends at B_K. v and the profile are chosen together, so that
// every step through the seam is as near the blocks' own median step as can be, of nearly
// equal choices the faster.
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

// Where blended frame i stands: A at time s of the end block (s in [0, K]: source frame
// T - K + s), B at time r of the start block (r in [1, K]: source frame r), and theta.
struct SeamPlace {
  double s = 0, r = 0, theta = 0;
};

// A seam: the speed v of both blocks through it and the profile theta_0 = 0 .. theta_K = 1.
struct LoopSeam {
  double speed = 1;
  std::vector<double> theta;
  int overlap() const { return int(theta.size()) - 1; }
  // s = v i, r = K - v (K - i).
  SeamPlace place(int i) const;
};

// The (up to) four source frames a place is made of: A_j, A_{j+1} (the A side at the fraction
// fa between them), B_k, B_{k+1} (fb); 1-based frames of the loop's source of T frames. A
// whole time repeats its frame with fraction 0.
struct SeamFrames {
  int frame[4] = {1, 1, 1, 1};
  double fa = 0, fb = 0;
};
SeamFrames seam_frames(int T, int K, const SeamPlace& p);

// Spatial means and covariances of one channel of those four frames.
struct SeamFrameStats {
  double m[4] = {0, 0, 0, 0};
  double c[4][4] = {};
};
// The blended channel: sum_n w[n] (F_n - m_n) + mu: the A side (the variance-preserving blend
// of F_0 and F_1 at fa) and the B side (F_2, F_3 at fb) blended at theta. Its spread is
// (1 - theta) sigma_A + theta sigma_B with sigma_A = (1 - fa) sigma_0 + fa sigma_1 and sigma_B
// likewise (eqs. 4.3-4.5 at each of the three blends).
struct SeamWeights {
  double w[4] = {0, 0, 0, 0};
  double mu = 0;
};
SeamWeights seam_weights(const SeamFrameStats& st, double fa, double fb, double theta);

// The seam of the loop over all of src with overlap K: for each speed v of a grid (1, 0.95,
// .., 0), the profile of least largest departure of a step (mean |dh|) from m beyond 0.1 m (m:
// the median of the blocks' own 2K steps; a step within 10% of it is taken as ordinary) by
// dynamic programming over theta on 50 levels, the steps from the inner products of the
// heights of the 2K + 2 frames involved (sampled on a lattice of at most 4M values in all);
// each profile measured on the sampled heights; of the speeds within 1% of m of the least
// measured departure, the fastest, its profile remade on 200 levels twice with each step
// weighed by its measured mean |dh| / RMS. K < 2: v = 1 and theta_i = i/K.
LoopSeam loop_seam(const PatchSource& src, int K);

}  // namespace wc
