// The vector operations of the multigrid solver's conjugate gradients
// (recon/mass_flow_solver.cpp) on (u, v) pairs of fields of one size, in their own file so
// they are compiled for AVX2 with the flow stencils (recon/CMakeLists.txt): element-wise, the
// same floats as scalar code; the dot product sums in double over four interleaved partial
// sums (elements i ≡ 0..3 mod 4, then (s0 + s1) + (s2 + s3)), not one running sum, so the
// adds do not wait on each other.
#pragma once
#include "core/field.h"

namespace wc {

// Σ a·b + c·d in double.
double cg_dot(const Field& a, const Field& b, const Field& c, const Field& d);

// u += α pu, v += α pv, ru -= α qu, rv -= α qv; returns the largest |α pu|, |α pv| (NaN, if
// any, above infinity).
float cg_step(float alpha, const Field& pu, const Field& pv, const Field& qu, const Field& qv,
              Field& u, Field& v, Field& ru, Field& rv);

// pu = du + β pu, pv = dv + β pv.
void cg_direction(float beta, const Field& du, const Field& dv, Field& pu, Field& pv);

}  // namespace wc
