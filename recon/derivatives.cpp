// Whole-field forms of the stencils in derivatives.h.
#include "recon/derivatives.h"

#include "core/parallel.h"

namespace wc {

void cube_derivative_fields(const Field& e0, const Field& e1, Field& ex, Field& ey, Field& et) {
  const int w = e0.width(), h = e0.height();
  ex = Field(w, h);
  ey = Field(w, h);
  et = Field(w, h);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int yp = std::min(y + 1, h - 1);
      const float *a0 = e0.row(y), *b0 = e0.row(yp), *a1 = e1.row(y), *b1 = e1.row(yp);
      float *ox = ex.row(y), *oy = ey.row(y), *ot = et.row(y);
      for (int x = 0; x < w; ++x) {
        const CubeDerivatives d = cube_derivatives_at(a0, b0, a1, b1, x, std::min(x + 1, w - 1));
        ox[x] = d.ex;
        oy[x] = d.ey;
        ot[x] = d.et;
      }
    }
  });
}

Field central_dx(const Field& f) {
  const int w = f.width(), h = f.height();
  Field d(w, h);
  for (int y = 0; y < h; ++y) {
    const float* r = f.row(y);
    float* o = d.row(y);
    for (int x = 0; x < w; ++x) o[x] = central_dx_at(r, x, w);
  }
  return d;
}

Field central_dy(const Field& f) {
  const int w = f.width(), h = f.height();
  Field d(w, h);
  for (int y = 0; y < h; ++y) {
    const float *up = f.row(std::max(y - 1, 0)), *dn = f.row(std::min(y + 1, h - 1));
    float* o = d.row(y);
    for (int x = 0; x < w; ++x) o[x] = central_dy_at(up, dn, x);
  }
  return d;
}

}  // namespace wc
