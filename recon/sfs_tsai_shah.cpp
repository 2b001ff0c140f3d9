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
#include "core/parallel.h"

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

// One pixel's update given its gradient (p, q), brightness e, and its (Z, S) of iterate n−1.
static inline void update_pixel(float p, float q, float e, const SfsLight& l, float z_prev,
                                float& s, float& z_next) {
  const float pq = 1.0f + p * p + q * q;
  const float root = std::sqrt(pq);
  const float dot = 1.0f + p * l.ps + q * l.qs;
  const float r = std::max(0.0f, dot * l.inv_norm / root);
  const float f = e - r;
  const float dfdz =
      -((l.ps + l.qs) * l.inv_norm / root - (p + q) * dot * l.inv_norm / (pq * root));
  const float denom = kWn + s * dfdz * dfdz;
  const float k = s * dfdz / denom;
  // (1 − K·df/dZ)·S of eq. A.5 equals S·Wn / (Wn + S·(df/dZ)²); the second form avoids the
  // cancellation of 1 − K·df/dZ (K·df/dZ is within ~1e-5 of 1) in single precision.
  s = s * kWn / denom;
  z_next = z_prev - k * f;
}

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
        for (int x = 0; x < w; ++x) update_pixel(0.0f, 0.0f, e[x], light, z[x], sr[x], zn[x]);
        continue;
      }
      const float* up = z_prev.row(y - 1);
      update_pixel(0.0f, 0.0f, e[0], light, z[0], sr[0], zn[0]);
      for (int x = 1; x < w; ++x)
        update_pixel(z[x] - z[x - 1], z[x] - up[x], e[x], light, z[x], sr[x], zn[x]);
    }
  });
}

Field sfs_tsai_shah(const Field& brightness, const SfsParams& params) {
  if (params.iterations < 1)
    throw UsageError("iterations " + std::to_string(params.iterations) +
                     ": expected a positive integer");
  const SfsLight light = sfs_light(params);
  const int w = brightness.width(), h = brightness.height();
  Field z(w, h, 0.0f), zn(w, h, 0.0f), s(w, h, kInitialS);
  for (int n = 0; n < params.iterations; ++n) {
    sfs_iterate(brightness, light, z, zn, s);
    std::swap(z, zn);
  }
  return z;
}

}  // namespace wc
