// The finite-difference stencils that recon/'s solvers share: the brightness derivatives of the
// 2x2x2 cube (thesis eqs. 3.11-3.13, ../shared/docs/method.md) and central differences. Each
// has a per-pixel form, for loops that form it where it is read, and a whole-field form; both
// are the same float operations, so every caller gets bit-identical values.
#pragma once
#include <algorithm>

#include "core/field.h"

namespace wc {

// Ex, Ey, Et at one pixel: each the average of four first differences along the edges of the
// cube x..xp, y..y+1, t..t+1. a = row y, b = row y+1 (clamped by the caller); 0 = frame t,
// 1 = frame t+1; xp = min(x + 1, width - 1). Always inlined: mass_flow.cpp is built for AVX2
// and must not share an out-of-line copy with other files.
struct CubeDerivatives {
  float ex, ey, et;
};
[[gnu::always_inline]] inline CubeDerivatives cube_derivatives_at(const float* a0, const float* b0,
                                                                  const float* a1, const float* b1,
                                                                  int x, int xp) {
  return {0.25f * (a0[xp] - a0[x] + b0[xp] - b0[x] + a1[xp] - a1[x] + b1[xp] - b1[x]),
          0.25f * (b0[x] - a0[x] + b0[xp] - a0[xp] + b1[x] - a1[x] + b1[xp] - a1[xp]),
          0.25f * (a1[x] - a0[x] + a1[xp] - a0[xp] + b1[x] - b0[x] + b1[xp] - b0[xp])};
}

// The cube derivatives of two frames as fields, the far cube faces clamped at the border.
// e0 and e1 must be non-empty and the same size (the callers check, with their own message);
// ex, ey, et are resized to that size.
void cube_derivative_fields(const Field& e0, const Field& e1, Field& ex, Field& ey, Field& et);

// Central differences (f(x+1) - f(x-1)) / 2 at one pixel, neighbours past the border copying
// the nearest pixel: along a row r of width w, or between the rows above (up) and below (dn).
[[gnu::always_inline]] inline float central_dx_at(const float* r, int x, int w) {
  return 0.5f * (r[std::min(x + 1, w - 1)] - r[std::max(x - 1, 0)]);
}
[[gnu::always_inline]] inline float central_dy_at(const float* up, const float* dn, int x) {
  return 0.5f * (dn[x] - up[x]);
}

// Central differences of a whole field.
Field central_dx(const Field& f);
Field central_dy(const Field& f);

}  // namespace wc
