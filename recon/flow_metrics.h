// Optical-flow accuracy against ground truth, as the Middlebury benchmark (Baker et al. 2011)
// reports it: average end-point error and average angular error (Barron et al. 1994).
#pragma once
#include "core/flo_io.h"

namespace wc {

// A ground-truth vector with |u| or |v| above this (or not finite) is unknown.
constexpr float kUnknownFlow = 1e9f;
bool flow_known(float u, float v);

struct FlowErrors {
  double aepe = 0;      // mean of |w − w_gt| over the known pixels, pixels
  double aae_deg = 0;   // mean angle between (u, v, 1) and (u_gt, v_gt, 1), degrees
  long long known = 0;  // pixels with a known ground-truth vector
};

// Errors of `flow` against `truth` (same size; Error otherwise). Unknown ground-truth
// vectors are skipped; with no known vector, known = 0 and the errors are 0.
FlowErrors flow_errors(const FlowField& flow, const FlowField& truth);

}  // namespace wc
