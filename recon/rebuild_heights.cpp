// Heights rebuilt from velocities (thesis eq. 3.40, Section 3.4, read as method.md) and the
// height error of eq. 3.46.
//   Eq. 3.40 on the depth d = max(H0 + h, min_depth):  d(t+1) = d(t) - d(t) (u_x + v_y),
//   u_x, v_y central differences (borders copy the nearest pixel).
//   With advection (∂d/∂t + u·∇d = -d ∇·u) the transport is a semi-Lagrangian step (Stam,
//   "Stable Fluids", thesis Section 2.1): d*(x) = d(t)(x - u(x)) sampled bilinearly, then
//   d(t+1) = d* - d* (u_x + v_y). Forward Euler with central differences for u·∇d is unstable
//   (method.md); the backtrace is stable for any step.
//   Eq. 3.46: ED = 1/(MN) Σ |h_SFS - h_model|.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "recon/mass_flow.h"

namespace wc {

Field rebuild_height_step(const Field& h, const Field& u, const Field& v,
                          const MassFlowParams& params) {
  if (h.empty() || !h.same_size(u) || !h.same_size(v))
    throw Error("rebuild heights: heights and velocities must be non-empty and the same size");
  if (!(params.base_depth > 0) || !(params.min_depth > 0))
    throw Error("rebuild heights: base_depth and min_depth must be positive");
  const int w = h.width(), ht = h.height();
  const float h0 = params.base_depth, dmin = params.min_depth;
  Field d(w, ht);
  for (std::size_t i = 0; i < h.size(); ++i) d.data()[i] = std::max(h0 + h.data()[i], dmin);
  const Field ux = central_dx(u), vy = central_dy(v);
  Field out(w, ht);
  parallel_for(0, ht, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float *pu = u.row(y), *pv = v.row(y), *pd = d.row(y);
      const float *dux = ux.row(y), *dvy = vy.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) {
        const float dt = params.advection ? d.sample(float(x) - pu[x], float(y) - pv[x]) : pd[x];
        o[x] = std::max(dt - dt * (dux[x] + dvy[x]), dmin) - h0;
      }
    }
  });
  return out;
}

double height_error(const Field& sfs, const Field& model) {
  if (sfs.empty() || !sfs.same_size(model))
    throw Error("height error: the two height fields must be non-empty and the same size");
  double sum = 0;
  for (std::size_t i = 0; i < sfs.size(); ++i)
    sum += std::abs(double(sfs.data()[i]) - double(model.data()[i]));
  return sum / double(sfs.size());
}

}  // namespace wc
