// Conjugate-gradient vector operations (cg_vectors.h).
#include "recon/cg_vectors.h"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace wc {

double cg_dot(const Field& a, const Field& b, const Field& c, const Field& d) {
  const float* __restrict pa = a.data(), * __restrict pb = b.data();
  const float* __restrict pc = c.data(), * __restrict pd = d.data();
  const std::size_t n = a.size(), n4 = n / 4 * 4;
  double s[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n4; i += 4)
    for (std::size_t k = 0; k < 4; ++k)
      s[k] += double(pa[i + k]) * pb[i + k] + double(pc[i + k]) * pd[i + k];
  for (std::size_t i = n4; i < n; ++i) s[i - n4] += double(pa[i]) * pb[i] + double(pc[i]) * pd[i];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

float cg_step(float alpha, const Field& pu, const Field& pv, const Field& qu, const Field& qv,
              Field& u, Field& v, Field& ru, Field& rv) {
  const float* __restrict p0 = pu.data(), * __restrict p1 = pv.data();
  const float* __restrict q0 = qu.data(), * __restrict q1 = qv.data();
  float* __restrict u0 = u.data(), * __restrict u1 = v.data();
  float* __restrict r0 = ru.data(), * __restrict r1 = rv.data();
  std::uint32_t c = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const float du = alpha * p0[i], dv = alpha * p1[i];
    u0[i] += du;
    u1[i] += dv;
    r0[i] -= alpha * q0[i];
    r1[i] -= alpha * q1[i];
    // |d| as ordered bits: non-negative floats order as their bit patterns, NaN above ∞.
    c = std::max(c, std::max(std::bit_cast<std::uint32_t>(du) & 0x7fffffffu,
                             std::bit_cast<std::uint32_t>(dv) & 0x7fffffffu));
  }
  return std::bit_cast<float>(c);
}

void cg_direction(float beta, const Field& du, const Field& dv, Field& pu, Field& pv) {
  const float* __restrict d0 = du.data(), * __restrict d1 = dv.data();
  float* __restrict p0 = pu.data(), * __restrict p1 = pv.data();
  for (std::size_t i = 0; i < pu.size(); ++i) {
    p0[i] = d0[i] + beta * p0[i];
    p1[i] = d1[i] + beta * p1[i];
  }
}

}  // namespace wc
