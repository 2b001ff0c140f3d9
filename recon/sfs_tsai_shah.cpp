// Shape-from-shading by Tsai & Shah (1994), thesis Appendix A, eqs. A.1–A.10, read as
// ../shared/docs/method.md:
//   p = Z(x,y) − Z(x−1,y), q = Z(x,y) − Z(x,y−1)           (A.7, A.8; 0 on row 0 / column 0)
//   R = max(0, (1 + p·ps + q·qs) / (√(1+p²+q²)·√(1+ps²+qs²)))  (Lambertian reflectance map)
//   f = E − R, df/dZ as eq. A.6
//   K = S·df/dZ / (Wn + S·(df/dZ)²), Wn = 1e-8               (A.2, A.3)
//   S ← (1 − K·df/dZ)·S                                      (A.5)
//   Z ← Z + K·(−f)                                            (A.1)
// Z starts at 0 and S at 0.01 everywhere. Jacobi order: every pixel reads iterate n−1 (two Z
// buffers); S is per pixel and only read at its own pixel, so it is updated in place.
#include "recon/sfs_tsai_shah.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/field_buffer.h"
#include "core/parallel.h"

#if defined(__AVX2__) || defined(__AVX512F__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace wc {

namespace {

constexpr float kWn = 1e-8f;        // process-noise variance of eq. A.2
constexpr float kInitialS = 0.01f;  // S^0 of eq. A.5
constexpr float kFrontalNudge = 0.01f;

}  // namespace

SfsLight sfs_light(const SfsParams& params) {
  if (!std::isfinite(params.sx) || !std::isfinite(params.sy) || !std::isfinite(params.sz))
    throw UsageError("light " + std::to_string(params.sx) + "," + std::to_string(params.sy) + "," +
                     std::to_string(params.sz) + ": expected finite numbers");
  if (params.sz == 0.0f)
    throw UsageError("light " + std::to_string(params.sx) + "," + std::to_string(params.sy) +
                     ",0: Sz must not be 0 (ps = Sx/Sz, qs = Sy/Sz)");
  float sx = params.sx, sy = params.sy;
  // With ps = qs = 0 and Z = 0, df/dZ is 0 and nothing ever updates: the original program
  // replaces a frontal light's Sx = Sy = 0 by 0.01 (method.md).
  if (sx == 0.0f && sy == 0.0f) sx = sy = kFrontalNudge;
  SfsLight l;
  l.ps = sx / params.sz;
  l.qs = sy / params.sz;
  l.inv_norm = 1.0f / std::sqrt(1.0f + l.ps * l.ps + l.qs * l.qs);
  return l;
}

namespace {

inline float sqrt_of(float v) {
  return std::sqrt(v);
}
inline float max_of(float a, float b) {
  return std::max(a, b);
}

// kLanes floats: AVX-512's 16 or AVX2's 8 where this file is built for them
// (recon/CMakeLists.txt), else SSE2's 4. GCC can't vectorise std::sqrt without
// -fno-math-errno (it keeps a scalar errno path, ~5× slower), hence this small explicit type:
// the vector square root is the IEEE one, lane by lane, as are + − × ÷.
#if defined(__AVX512F__)
struct FV {
  __m512 v;
  friend FV operator+(FV a, FV b) { return {_mm512_add_ps(a.v, b.v)}; }
  friend FV operator-(FV a, FV b) { return {_mm512_sub_ps(a.v, b.v)}; }
  friend FV operator*(FV a, FV b) { return {_mm512_mul_ps(a.v, b.v)}; }
  friend FV operator/(FV a, FV b) { return {_mm512_div_ps(a.v, b.v)}; }
  // The masked forms with every lane set (the plain ones pass GCC 12 an "undefined" source it
  // warns about): the same instructions.
  friend FV sqrt_of(FV a) { return {_mm512_mask_sqrt_ps(a.v, __mmask16(0xffff), a.v)}; }
  // max_of(0, NaN) is 0 like std::max(0.0f, NaN): the max returns its second operand then.
  friend FV max_of(FV a, FV b) { return {_mm512_mask_max_ps(a.v, __mmask16(0xffff), b.v, a.v)}; }
  static FV splat(float f) { return {_mm512_set1_ps(f)}; }
  static FV load(const float* p) { return {_mm512_loadu_ps(p)}; }
  void store(float* p) const { _mm512_storeu_ps(p, v); }
};
constexpr int kLanes = 16;
#elif defined(__AVX2__)
struct FV {
  __m256 v;
  friend FV operator+(FV a, FV b) { return {_mm256_add_ps(a.v, b.v)}; }
  friend FV operator-(FV a, FV b) { return {_mm256_sub_ps(a.v, b.v)}; }
  friend FV operator*(FV a, FV b) { return {_mm256_mul_ps(a.v, b.v)}; }
  friend FV operator/(FV a, FV b) { return {_mm256_div_ps(a.v, b.v)}; }
  friend FV sqrt_of(FV a) { return {_mm256_sqrt_ps(a.v)}; }
  friend FV max_of(FV a, FV b) { return {_mm256_max_ps(b.v, a.v)}; }
  static FV splat(float f) { return {_mm256_set1_ps(f)}; }
  static FV load(const float* p) { return {_mm256_loadu_ps(p)}; }
  void store(float* p) const { _mm256_storeu_ps(p, v); }
};
constexpr int kLanes = 8;
#elif defined(__SSE2__)
struct FV {
  __m128 v;
  friend FV operator+(FV a, FV b) { return {_mm_add_ps(a.v, b.v)}; }
  friend FV operator-(FV a, FV b) { return {_mm_sub_ps(a.v, b.v)}; }
  friend FV operator*(FV a, FV b) { return {_mm_mul_ps(a.v, b.v)}; }
  friend FV operator/(FV a, FV b) { return {_mm_div_ps(a.v, b.v)}; }
  friend FV sqrt_of(FV a) { return {_mm_sqrt_ps(a.v)}; }
  friend FV max_of(FV a, FV b) { return {_mm_max_ps(b.v, a.v)}; }
  static FV splat(float f) { return {_mm_set1_ps(f)}; }
  static FV load(const float* p) { return {_mm_loadu_ps(p)}; }
  void store(float* p) const { _mm_storeu_ps(p, v); }
};
constexpr int kLanes = 4;
#endif

// The update of one pixel, written once for a scalar T = float and for T = FV (kLanes pixels
// in a vector register). Every operation is an IEEE one (+ − × ÷ √ max), so both give the same
// bits. Inputs: gradient (p, q), brightness e, iterate n−1's z and s; outputs z_next and s.
template <typename T>
struct PixelMath {
  T ps, qs, inv_norm, ps_plus_qs, one, zero, wn;
  void update(T p, T q, T e, T z, T& s, T& z_next) const {
    const T pq = one + p * p + q * q;
    const T inv_root = one / sqrt_of(pq);  // 1/√(1+p²+q²); 1/(1+p²+q²)^1.5 = inv_root³
    const T dot = one + p * ps + q * qs;
    const T r = max_of(zero, dot * inv_norm * inv_root);
    const T f = e - r;
    const T dfdz = zero - (ps_plus_qs * inv_norm * inv_root -
                           (p + q) * dot * inv_norm * inv_root * inv_root * inv_root);
    const T inv_denom = one / (wn + s * dfdz * dfdz);
    const T k = s * dfdz * inv_denom;
    // (1 − K·df/dZ)·S of eq. A.5 equals S·Wn / (Wn + S·(df/dZ)²); the second form avoids the
    // cancellation of 1 − K·df/dZ (K·df/dZ is within ~1e-5 of 1) in single precision.
    s = s * wn * inv_denom;
    z_next = z - k * f;
  }
};

template <typename T>
PixelMath<T> pixel_math(const SfsLight& l, T (*make)(float)) {
  return {make(l.ps), make(l.qs), make(l.inv_norm), make(l.ps + l.qs),
          make(1.0f), make(0.0f), make(kWn)};
}

// One row of the sweep: pixels [x0, w) with p = z[x] − z[x−1] and q = z[x] − up[x], or, when
// `flat`, p = q = 0 (the first row and column). No allocation.
template <bool flat>
void sweep_row(int x0, int w, const float* e, const float* z, const float* up, float* zn, float* s,
               const SfsLight& l) {
  int x = x0;
#if defined(__SSE2__)
  const PixelMath<FV> m4 = pixel_math<FV>(l, FV::splat);
  const FV zero = FV::splat(0.0f);
  for (; x + kLanes <= w; x += kLanes) {
    const FV zc = FV::load(z + x);
    const FV p = flat ? zero : zc - FV::load(z + x - 1);
    const FV q = flat ? zero : zc - FV::load(up + x);
    FV sv = FV::load(s + x), out;
    m4.update(p, q, FV::load(e + x), zc, sv, out);
    sv.store(s + x);
    out.store(zn + x);
  }
#endif
  const PixelMath<float> m1 = pixel_math<float>(l, [](float f) { return f; });
  for (; x < w; ++x) {
    const float p = flat ? 0.0f : z[x] - z[x - 1];
    const float q = flat ? 0.0f : z[x] - up[x];
    m1.update(p, q, e[x], z[x], s[x], zn[x]);
  }
}

}  // namespace

void sfs_iterate(const Field& brightness, const SfsLight& light, const Field& z_prev, Field& z_next,
                 Field& s) {
  const int w = brightness.width(), h = brightness.height();
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* e = brightness.row(y);
      const float* z = z_prev.row(y);
      float* zn = z_next.row(y);
      float* sr = s.row(y);
      if (y == 0) {
        sweep_row<true>(0, w, e, z, z, zn, sr, light);
        continue;
      }
      sweep_row<true>(0, std::min(w, 1), e, z, z, zn, sr, light);
      sweep_row<false>(1, w, e, z, z_prev.row(y - 1), zn, sr, light);
    }
  });
}

void sfs_tsai_shah(const Field& brightness, const SfsParams& params, Field& z, SfsWorkspace& ws) {
  if (params.iterations < 1)
    throw UsageError("iterations " + std::to_string(params.iterations) +
                     ": expected a positive integer");
  const SfsLight light = sfs_light(params);
  const int w = brightness.width(), h = brightness.height();
  ensure_size(z, w, h);
  ensure_size(ws.z_next, w, h);
  ensure_size(ws.s, w, h);
  z.fill(0.0f);
  ws.s.fill(kInitialS);
  for (int n = 0; n < params.iterations; ++n) {
    sfs_iterate(brightness, light, z, ws.z_next, ws.s);
    std::swap(z, ws.z_next);  // buffers only: no copy, no allocation
  }
}

Field sfs_tsai_shah(const Field& brightness, const SfsParams& params) {
  Field z;
  SfsWorkspace ws;
  sfs_tsai_shah(brightness, params, z, ws);
  return z;
}

}  // namespace wc
