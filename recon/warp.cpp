// Bilinear and bicubic (Keys 1981, a = −0.5) warping by a flow field, the warping step of the
// coarse-to-fine Horn–Schunck method (IPOL 2013, Section "multi-scale"): I2(x + u(x)), and the
// exact gradient of the interpolant there.
//
// Both interpolations use one 4×4 neighbourhood: bicubic weights the taps −1..2 around the
// integer part, bilinear the taps 0, 1 (the other two weigh 0). A 4-wide vector holds one row
// of taps, so an interpolation is 4 vector loads and a few vector multiply-adds.
#include "recon/warp.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

typedef float f4 __attribute__((vector_size(16)));

inline f4 load4(const float* p) {
  f4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline float hsum(f4 v) {
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// The taps of an interpolation at (x, y): first tap (ix, iy), weights along x and y and their
// derivatives; `inner` when all 16 taps lie inside the field (no clamping needed).
struct Taps {
  int ix, iy;
  bool inner;
  f4 wx, wy, dx, dy;
};

// Keys weights for the taps at −1, 0, 1, 2 around the integer part (t the fractional part)
// and their derivatives d/dt.
inline void cubic(float t, f4& w, f4& d) {
  const float t2 = t * t, t3 = t2 * t;
  w = f4{0.5f * (-t3 + 2.0f * t2 - t), 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f),
         0.5f * (-3.0f * t3 + 4.0f * t2 + t), 0.5f * (t3 - t2)};
  d = f4{0.5f * (-3.0f * t2 + 4.0f * t - 1.0f), 0.5f * (9.0f * t2 - 10.0f * t),
         0.5f * (-9.0f * t2 + 8.0f * t + 1.0f), 0.5f * (3.0f * t2 - 2.0f * t)};
}

// Far-away or non-finite coordinates are clamped first (NaN fails both comparisons and
// becomes lo), so the integer conversion cannot overflow.
inline float clamp_coordinate(float x, float lo, float hi) {
  x = x >= lo ? x : lo;
  return x <= hi ? x : hi;
}

inline Taps taps_at(float x, float y, int w, int h, Interpolation interp) {
  x = clamp_coordinate(x, -2.0f, float(w + 1));
  y = clamp_coordinate(y, -2.0f, float(h + 1));
  int fx = int(x), fy = int(y);  // truncation, then floor for negatives
  fx -= float(fx) > x;
  fy -= float(fy) > y;
  const float tx = x - float(fx), ty = y - float(fy);
  Taps t;
  if (interp == Interpolation::Bicubic) {
    cubic(tx, t.wx, t.dx);
    cubic(ty, t.wy, t.dy);
    t.ix = fx - 1, t.iy = fy - 1;
  } else {
    t.wx = f4{1.0f - tx, tx, 0.0f, 0.0f}, t.dx = f4{-1.0f, 1.0f, 0.0f, 0.0f};
    t.wy = f4{1.0f - ty, ty, 0.0f, 0.0f}, t.dy = f4{-1.0f, 1.0f, 0.0f, 0.0f};
    t.ix = fx, t.iy = fy;
  }
  t.inner = t.ix >= 0 && t.iy >= 0 && t.ix + 4 <= w && t.iy + 4 <= h;
  return t;
}

// Row j of the taps (indices clamped to the field when not inner).
inline f4 tap_row(const Taps& t, const Field& f, int j) {
  if (t.inner) return load4(f.row(t.iy + j) + t.ix);
  const int w = f.width();
  const float* row = f.row(std::clamp(t.iy + j, 0, f.height() - 1));
  return f4{row[std::clamp(t.ix, 0, w - 1)], row[std::clamp(t.ix + 1, 0, w - 1)],
            row[std::clamp(t.ix + 2, 0, w - 1)], row[std::clamp(t.ix + 3, 0, w - 1)]};
}

// Columns weighted by wy (and dy): c[i] = Σ_j wy[j] f(ix + i, iy + j).
inline f4 columns(const Taps& t, const Field& f, f4* cd) {
  const f4 r0 = tap_row(t, f, 0), r1 = tap_row(t, f, 1), r2 = tap_row(t, f, 2),
           r3 = tap_row(t, f, 3);
  if (cd) *cd = t.dy[0] * r0 + t.dy[1] * r1 + t.dy[2] * r2 + t.dy[3] * r3;
  return t.wy[0] * r0 + t.wy[1] * r1 + t.wy[2] * r2 + t.wy[3] * r3;
}

inline float value_at(const Taps& t, const Field& f) {
  return hsum(t.wx * columns(t, f, nullptr));
}

void check_sizes(const Field& src, const Field& u, const Field& v) {
  if (!v.same_size(u)) throw Error("warp: flow components differ in size");
  if (!src.same_size(u)) throw Error("warp: image and flow differ in size");
}

// 1 where (px, py) lies in [0, W−1] × [0, H−1].
inline float inside_image(float px, float py, int w, int h) {
  return (px >= 0.0f && px <= float(w - 1) && py >= 0.0f && py <= float(h - 1)) ? 1.0f : 0.0f;
}

}  // namespace

float sample_bicubic(const Field& f, float x, float y) {
  return value_at(taps_at(x, y, f.width(), f.height(), Interpolation::Bicubic), f);
}

float sample(const Field& f, float x, float y, Interpolation interp) {
  return value_at(taps_at(x, y, f.width(), f.height(), interp), f);
}

void warp_by_flow(std::span<const Field* const> src, std::span<Field* const> dst, const Field& u,
                  const Field& v, Interpolation interp, Field* inside) {
  if (src.size() != dst.size()) throw Error("warp_by_flow: sources and outputs differ in number");
  const int w = u.width(), h = u.height();
  for (std::size_t i = 0; i < src.size(); ++i) {
    check_sizes(*src[i], u, v);
    if (!dst[i]->same_size(u)) *dst[i] = Field(w, h);
  }
  if (inside && !inside->same_size(u)) *inside = Field(w, h);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* ur = u.row(y);
      const float* vr = v.row(y);
      for (int x = 0; x < w; ++x) {
        const float px = float(x) + ur[x], py = float(y) + vr[x];
        const Taps t = taps_at(px, py, w, h, interp);
        for (std::size_t i = 0; i < src.size(); ++i) dst[i]->row(y)[x] = value_at(t, *src[i]);
        if (inside) inside->row(y)[x] = inside_image(px, py, w, h);
      }
    }
  });
}

void warp_with_gradient(const Field& src, const Field& u, const Field& v, Interpolation interp,
                        Field& value, Field& gx, Field& gy, Field* inside) {
  check_sizes(src, u, v);
  const int w = u.width(), h = u.height();
  for (Field* f : {&value, &gx, &gy})
    if (!f->same_size(u)) *f = Field(w, h);
  if (inside && !inside->same_size(u)) *inside = Field(w, h);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* ur = u.row(y);
      const float* vr = v.row(y);
      float* o = value.row(y);
      float* ox = gx.row(y);
      float* oy = gy.row(y);
      for (int x = 0; x < w; ++x) {
        const float px = float(x) + ur[x], py = float(y) + vr[x];
        const Taps t = taps_at(px, py, w, h, interp);
        f4 cd;
        const f4 c = columns(t, src, &cd);
        o[x] = hsum(t.wx * c);
        ox[x] = hsum(t.dx * c);
        oy[x] = hsum(t.wx * cd);
        if (inside) inside->row(y)[x] = inside_image(px, py, w, h);
      }
    }
  });
}

}  // namespace wc
