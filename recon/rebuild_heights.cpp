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
#include "core/field_buffer.h"
#include "recon/derivatives.h"
#include "recon/mass_flow.h"
#include "recon/solve_rows.h"

namespace wc {

namespace {

// Row y of eq. 3.40. One pass, no temporaries: d, u_x and v_y are formed where they are read
// (the same float operations as a depth field, central_dx_at / central_dy_at and
// Field::sample). The border columns clamp u's neighbours; the interior columns read them
// directly (the same values), in a loop without branches (it vectorises without advection).
template <bool Adv>
void rebuild_row(const Field& h, const Field& u, const Field& v, const MassFlowParams& params,
                 int y, float* __restrict o) {
  const int w = h.width(), ht = h.height();
  const float h0 = params.base_depth, dmin = params.min_depth;
  const float* __restrict hd = h.data();
  const float* __restrict pu = u.row(y), * __restrict pv = v.row(y), * __restrict ph = h.row(y);
  const float* __restrict vn = v.row(std::max(y - 1, 0));
  const float* __restrict vs = v.row(std::min(y + 1, ht - 1));
  const auto depth = [=](int x, int yy) {
    return std::max(h0 + hd[std::size_t(yy) * std::size_t(w) + std::size_t(x)], dmin);
  };
  const auto at = [=](int x, float ux) {
    const float vy = central_dy_at(vn, vs, x);
    float dt;
    if constexpr (Adv) {
      // Bilinear sample of d at (x - u, y - v), clamp-to-edge (Field::sample).
      const float sx = std::clamp(float(x) - pu[x], 0.0f, float(w - 1));
      const float sy = std::clamp(float(y) - pv[x], 0.0f, float(ht - 1));
      const int x0 = std::min(int(sx), w - 1), y0s = std::min(int(sy), ht - 1);
      const int x1 = std::min(x0 + 1, w - 1), y1s = std::min(y0s + 1, ht - 1);
      const float fx = sx - float(x0), fy = sy - float(y0s);
      const float a = depth(x0, y0s) * (1 - fx) + depth(x1, y0s) * fx;
      const float b = depth(x0, y1s) * (1 - fx) + depth(x1, y1s) * fx;
      dt = a * (1 - fy) + b * fy;
    } else {
      dt = std::max(h0 + ph[x], dmin);
    }
    o[x] = std::max(dt - dt * (ux + vy), dmin) - h0;
  };
  at(0, central_dx_at(pu, 0, w));
  for (int x = 1; x < w - 1; ++x) at(x, 0.5f * (pu[x + 1] - pu[x - 1]));
  if (w > 1) at(w - 1, central_dx_at(pu, w - 1, w));
}

}  // namespace

Field rebuild_height_step(const Field& h, const Field& u, const Field& v,
                          const MassFlowParams& params) {
  Field out;
  rebuild_height_step(h, u, v, params, out);
  return out;
}

void rebuild_height_step(const Field& h, const Field& u, const Field& v,
                         const MassFlowParams& params, Field& out) {
  if (&out == &h || &out == &u || &out == &v)
    throw Error("internal: rebuild heights into one of its inputs");
  if (h.empty() || !h.same_size(u) || !h.same_size(v))
    throw Error("rebuild heights: heights and velocities must be non-empty and the same size");
  if (!(params.base_depth > 0) || !(params.min_depth > 0))
    throw Error("rebuild heights: base_depth and min_depth must be positive");
  ensure_size(out, h.width(), h.height());  // every pixel is written below
  solver_rows(0, h.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      params.advection ? rebuild_row<true>(h, u, v, params, y, out.row(y))
                       : rebuild_row<false>(h, u, v, params, y, out.row(y));
  });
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
