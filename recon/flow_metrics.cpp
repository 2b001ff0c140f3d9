// Middlebury flow errors (Baker et al., "A Database and Evaluation Methodology for Optical
// Flow", IJCV 2011): end-point error |w − w_gt| and the angular error of Barron, Fleet &
// Beauchemin (1994), acos((u u_gt + v v_gt + 1) / sqrt((u² + v² + 1)(u_gt² + v_gt² + 1))),
// averaged over the pixels whose ground truth is known (|u|, |v| <= 1e9).
#include "recon/flow_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"

namespace wc {

bool flow_known(float u, float v) {
  return std::isfinite(u) && std::isfinite(v) && std::fabs(u) <= kUnknownFlow &&
         std::fabs(v) <= kUnknownFlow;
}

FlowErrors flow_errors(const FlowField& flow, const FlowField& truth) {
  if (!flow.u.same_size(flow.v) || !truth.u.same_size(truth.v) || !flow.u.same_size(truth.u))
    throw Error("flow is " + size_text(flow.u) + " but the ground truth is " + size_text(truth.u));
  double epe = 0, ang = 0;
  long long n = 0;
  for (std::size_t i = 0; i < flow.u.size(); ++i) {
    const double gu = truth.u.data()[i], gv = truth.v.data()[i];
    if (!flow_known(float(gu), float(gv))) continue;
    const double u = flow.u.data()[i], v = flow.v.data()[i];
    epe += std::hypot(u - gu, v - gv);
    const double c =
        (u * gu + v * gv + 1.0) / std::sqrt((u * u + v * v + 1.0) * (gu * gu + gv * gv + 1.0));
    ang += std::acos(std::clamp(c, -1.0, 1.0));
    ++n;
  }
  FlowErrors e;
  e.known = n;
  if (n > 0) {
    e.aepe = epe / double(n);
    e.aae_deg = ang / double(n) * 180.0 / std::numbers::pi;
  }
  return e;
}

}  // namespace wc
