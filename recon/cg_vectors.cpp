// Conjugate-gradient vector operations (cg_vectors.h).
#include "recon/cg_vectors.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#ifdef __AVX2__
#include <immintrin.h>
#endif

namespace wc {

namespace {

// |d| as ordered bits: non-negative floats order as their bit patterns, NaN above ∞.
inline std::uint32_t abs_bits(float d) {
  return std::bit_cast<std::uint32_t>(d) & 0x7fffffffu;
}

}  // namespace

double cg_dot(const Field& a, const Field& b, const Field& c, const Field& d) {
  const float* __restrict pa = a.data(), * __restrict pb = b.data();
  const float* __restrict pc = c.data(), * __restrict pd = d.data();
  const std::size_t n = a.size(), n4 = n / 4 * 4;
  double s[4] = {0, 0, 0, 0};
  std::size_t i0 = 0;
#ifdef __AVX2__
  // The four partial sums in one register: the same operations as the loop below.
  __m256d acc = _mm256_setzero_pd();
  for (; i0 < n4; i0 += 4) {
    const __m256d ab = _mm256_mul_pd(_mm256_cvtps_pd(_mm_loadu_ps(pa + i0)),
                                     _mm256_cvtps_pd(_mm_loadu_ps(pb + i0)));
    const __m256d cd = _mm256_mul_pd(_mm256_cvtps_pd(_mm_loadu_ps(pc + i0)),
                                     _mm256_cvtps_pd(_mm_loadu_ps(pd + i0)));
    acc = _mm256_add_pd(acc, _mm256_add_pd(ab, cd));
  }
  _mm256_storeu_pd(s, acc);
#endif
  for (std::size_t i = i0; i < n4; i += 4)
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
  const std::size_t n = u.size();
  std::uint32_t c = 0;
  std::size_t i = 0;
#ifdef __AVX2__
  // Written out: GCC 12 does not vectorise this loop ("no vectype"); the same operations on
  // eight elements at a time.
  const __m256 a = _mm256_set1_ps(alpha);
  const __m256i abs_mask = _mm256_set1_epi32(0x7fffffff);
  __m256i cm = _mm256_setzero_si256();
  for (; i + 8 <= n; i += 8) {
    const __m256 du = _mm256_mul_ps(a, _mm256_loadu_ps(p0 + i));
    const __m256 dv = _mm256_mul_ps(a, _mm256_loadu_ps(p1 + i));
    _mm256_storeu_ps(u0 + i, _mm256_add_ps(_mm256_loadu_ps(u0 + i), du));
    _mm256_storeu_ps(u1 + i, _mm256_add_ps(_mm256_loadu_ps(u1 + i), dv));
    _mm256_storeu_ps(
        r0 + i, _mm256_sub_ps(_mm256_loadu_ps(r0 + i), _mm256_mul_ps(a, _mm256_loadu_ps(q0 + i))));
    _mm256_storeu_ps(
        r1 + i, _mm256_sub_ps(_mm256_loadu_ps(r1 + i), _mm256_mul_ps(a, _mm256_loadu_ps(q1 + i))));
    cm = _mm256_max_epu32(cm, _mm256_and_si256(_mm256_castps_si256(du), abs_mask));
    cm = _mm256_max_epu32(cm, _mm256_and_si256(_mm256_castps_si256(dv), abs_mask));
  }
  alignas(32) std::uint32_t lanes[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), cm);
  for (std::uint32_t l : lanes) c = std::max(c, l);
#endif
  for (; i < n; ++i) {
    const float du = alpha * p0[i], dv = alpha * p1[i];
    u0[i] += du;
    u1[i] += dv;
    r0[i] -= alpha * q0[i];
    r1[i] -= alpha * q1[i];
    c = std::max(c, std::max(abs_bits(du), abs_bits(dv)));
  }
  return std::bit_cast<float>(c);
}

void cg_direction(float beta, const Field& du, const Field& dv, Field& pu, Field& pv) {
  const float* __restrict d0 = du.data(), * __restrict d1 = dv.data();
  float* __restrict p0 = pu.data(), * __restrict p1 = pv.data();
  const std::size_t n = pu.size();
  for (std::size_t i = 0; i < n; ++i) {
    p0[i] = d0[i] + beta * p0[i];
    p1[i] = d1[i] + beta * p1[i];
  }
}

}  // namespace wc
