// Automatic loop points (beyond the thesis; the frame-distance matrix of video textures,
// Schödl et al. 2000): which stretch of a clip, and how long a blend, make the least visible
// loop. The loop of Section 4.3 over source frames a..a+L-1 with overlap K blends frame
// a-1+L-K+i into frame a-1+i (i = 1..K); those pairs are what the viewer sees merged, so the
// seam cost is their mean distance, the distances taken from one streaming pass over the
// clip that keeps a small signature of every frame (heights and velocities box-filtered to
// at most 48×48), not the clip. Distances are in units of the clip's own median
// frame-to-frame distance (a cost of 1 merges frames as different as two consecutive ones).
#pragma once
#include <vector>

#include "core/patch_source.h"

namespace wc {

// D(i, j) for all frames of a clip (1-based), symmetric, D(i, i) = 0:
// (d_h(i, j) / m_h + d_uv(i, j) / m_uv) / 2 with d the RMS difference of the signatures of the
// heights (h) and of the velocities (u and v), m its median over consecutive frames.
class FrameDistances {
 public:
  explicit FrameDistances(const PatchSource& src);
  int frames() const { return n_; }
  double operator()(int i, int j) const { return d_[std::size_t(i - 1) * n_ + (j - 1)]; }
  // The spread of frame i's signature in the same units: (sigma_h / m_h + sigma_uv / m_uv) / 2,
  // sigma the RMS about the signature's mean (so D(i, j)^2 ~ S_i^2 + S_j^2 - 2 rho S_i S_j).
  double spread(int i) const { return s_[std::size_t(i - 1)]; }

 private:
  int n_ = 0;
  std::vector<double> d_, s_;
};

struct LoopSearch {
  int min_overlap = 1, max_overlap = 1;  // K
  int min_frames = 1;                    // the loop's output frames, L - K
};

struct LoopChoice {
  int start = 1, length = 0, overlap = 1;  // source frames start..start+length-1, K
  double cost = 0;      // blend_step_cost: the seam's largest departure from an ordinary step
  double distance = 0;  // seam_cost: the mean distance of the blended pairs
  bool automatic = false;
};

// Mean D over the K blended pairs of the loop over start..start+length-1 (Schödl's distance
// filtered over the blend window).
double seam_cost(const FrameDistances& d, int start, int length, int overlap);

// How far the steps the viewer sees through the loop's seam are from ordinary ones: the
// largest |step - 1| over the steps into the K blended frames and the wrap B_K -> B_{K+1}, in
// median source steps (0: every step as large as the clip's median step), predicted from D for
// the blend author/loop_profile.h makes: at speed v the step into blended frame i is the
// blocks' own motion (v times their steps, weighted by the spherical blend's p and q and
// correlated as the pair is) and the turn from A to B (the pair's angle Phi_i times its spread,
// over K) in quadrature, theta_i = i/K; v chosen as the blend chooses it (the least largest
// |step - m| beyond 0.1 m, m the median of the blended blocks' own 2K steps; ties within 1% of
// m: the faster).
double blend_step_cost(const FrameDistances& d, int start, int length, int overlap);

// The seam of least cost with overlap in [min, max], length >= 2 K and length - K >=
// min_frames: the 4096 loops of least seam_cost, and of those the one of least
// blend_step_cost (ties: less distance, the longer loop, the longer blend, the earlier
// start). Throws Error when no loop satisfies the search.
LoopChoice choose_loop(const FrameDistances& d, const LoopSearch& search);

}  // namespace wc
