// Bilinear and bicubic (Keys 1981, a = −0.5) warping by a flow field, the warping step of the
// coarse-to-fine Horn–Schunck method (IPOL 2013, Section "multi-scale"): I2(x + u(x)).
#include "recon/warp.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

// Keys weights for the taps at −1, 0, 1, 2 around the integer part, t = fractional part.
inline void cubic_weights(float t, float w[4]) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t3 + 2.0f * t2 - t);
  w[1] = 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f);
  w[2] = 0.5f * (-3.0f * t3 + 4.0f * t2 + t);
  w[3] = 0.5f * (t3 - t2);
}

// Taps and weights of one interpolation at (x, y): N = 2 (bilinear) or 4 (bicubic) taps per
// axis starting at (ix, iy); `inner` when all taps lie inside the field (no clamping needed).
// Far-away or non-finite points are clamped first so the integer conversion cannot overflow.
template <int N>
struct Taps {
  int ix, iy;
  bool inner;
  float wx[N], wy[N];
};

template <int N>
inline Taps<N> taps_at(float x, float y, int w, int h) {
  if (!std::isfinite(x)) x = 0.0f;
  if (!std::isfinite(y)) y = 0.0f;
  x = std::clamp(x, -2.0f, float(w + 1));
  y = std::clamp(y, -2.0f, float(h + 1));
  const float fx = std::floor(x), fy = std::floor(y);
  Taps<N> t;
  t.ix = int(fx) - (N / 2 - 1);
  t.iy = int(fy) - (N / 2 - 1);
  t.inner = t.ix >= 0 && t.iy >= 0 && t.ix + N <= w && t.iy + N <= h;
  const float tx = x - fx, ty = y - fy;
  if constexpr (N == 4) {
    cubic_weights(tx, t.wx);
    cubic_weights(ty, t.wy);
  } else {
    t.wx[0] = 1.0f - tx, t.wx[1] = tx;
    t.wy[0] = 1.0f - ty, t.wy[1] = ty;
  }
  return t;
}

template <int N>
inline float apply(const Taps<N>& t, const Field& f) {
  float acc = 0.0f;
  if (t.inner) {
    for (int j = 0; j < N; ++j) {
      const float* row = f.row(t.iy + j) + t.ix;
      float r = 0.0f;
      for (int i = 0; i < N; ++i) r += t.wx[i] * row[i];
      acc += t.wy[j] * r;
    }
    return acc;
  }
  const int w = f.width(), h = f.height();
  int xi[N];
  for (int i = 0; i < N; ++i) xi[i] = std::clamp(t.ix + i, 0, w - 1);
  for (int j = 0; j < N; ++j) {
    const float* row = f.row(std::clamp(t.iy + j, 0, h - 1));
    float r = 0.0f;
    for (int i = 0; i < N; ++i) r += t.wx[i] * row[xi[i]];
    acc += t.wy[j] * r;
  }
  return acc;
}

template <int N>
void warp_rows(std::span<const Field* const> src, std::span<Field* const> dst, const Field& u,
               const Field& v, Field* inside) {
  const int w = u.width(), h = u.height();
  const float xmax = float(w - 1), ymax = float(h - 1);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* ur = u.row(y);
      const float* vr = v.row(y);
      for (int x = 0; x < w; ++x) {
        const float px = float(x) + ur[x], py = float(y) + vr[x];
        const Taps<N> t = taps_at<N>(px, py, w, h);
        for (std::size_t i = 0; i < src.size(); ++i) dst[i]->row(y)[x] = apply(t, *src[i]);
        if (inside)
          inside->row(y)[x] = (px >= 0.0f && px <= xmax && py >= 0.0f && py <= ymax) ? 1.0f : 0.0f;
      }
    }
  });
}

// d/dt of the Keys weights.
inline void cubic_derivative_weights(float t, float w[4]) {
  const float t2 = t * t;
  w[0] = 0.5f * (-3.0f * t2 + 4.0f * t - 1.0f);
  w[1] = 0.5f * (9.0f * t2 - 10.0f * t);
  w[2] = 0.5f * (-9.0f * t2 + 8.0f * t + 1.0f);
  w[3] = 0.5f * (3.0f * t2 - 2.0f * t);
}

// Value and gradient of the interpolant (bicubic: Keys; bilinear: its one-sided slopes) at
// (x, y), from one set of taps.
template <int N>
inline void value_and_gradient(const Field& f, float x, float y, float& val, float& gx, float& gy) {
  const int w = f.width(), h = f.height();
  if (!std::isfinite(x)) x = 0.0f;
  if (!std::isfinite(y)) y = 0.0f;
  x = std::clamp(x, -2.0f, float(w + 1));
  y = std::clamp(y, -2.0f, float(h + 1));
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = int(fx) - (N / 2 - 1), iy = int(fy) - (N / 2 - 1);
  const float tx = x - fx, ty = y - fy;
  float wx[N], wy[N], dx[N], dy[N];
  if constexpr (N == 4) {
    cubic_weights(tx, wx);
    cubic_weights(ty, wy);
    cubic_derivative_weights(tx, dx);
    cubic_derivative_weights(ty, dy);
  } else {
    wx[0] = 1.0f - tx, wx[1] = tx, dx[0] = -1.0f, dx[1] = 1.0f;
    wy[0] = 1.0f - ty, wy[1] = ty, dy[0] = -1.0f, dy[1] = 1.0f;
  }
  int xi[N];
  const bool inner = ix >= 0 && ix + N <= w;
  for (int i = 0; i < N; ++i) xi[i] = inner ? ix + i : std::clamp(ix + i, 0, w - 1);
  val = gx = gy = 0.0f;
  for (int j = 0; j < N; ++j) {
    const float* row = f.row(std::clamp(iy + j, 0, h - 1));
    float r = 0.0f, rd = 0.0f;
    for (int i = 0; i < N; ++i) {
      const float p = row[xi[i]];
      r += wx[i] * p;
      rd += dx[i] * p;
    }
    val += wy[j] * r;
    gx += wy[j] * rd;
    gy += dy[j] * r;
  }
}

template <int N>
void warp_gradient_rows(const Field& src, const Field& u, const Field& v, Field& val, Field& gx,
                        Field& gy, Field* inside) {
  const int w = u.width(), h = u.height();
  const float xmax = float(w - 1), ymax = float(h - 1);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* ur = u.row(y);
      const float* vr = v.row(y);
      float* o = val.row(y);
      float* ox = gx.row(y);
      float* oy = gy.row(y);
      for (int x = 0; x < w; ++x) {
        const float px = float(x) + ur[x], py = float(y) + vr[x];
        value_and_gradient<N>(src, px, py, o[x], ox[x], oy[x]);
        if (inside)
          inside->row(y)[x] = (px >= 0.0f && px <= xmax && py >= 0.0f && py <= ymax) ? 1.0f : 0.0f;
      }
    }
  });
}

}  // namespace

void warp_with_gradient(const Field& src, const Field& u, const Field& v, Interpolation interp,
                        Field& value, Field& gx, Field& gy, Field* inside) {
  if (!v.same_size(u) || !src.same_size(u))
    throw Error("warp_with_gradient: image and flow differ in size");
  const int w = u.width(), h = u.height();
  for (Field* f : {&value, &gx, &gy})
    if (!f->same_size(u)) *f = Field(w, h);
  if (inside && !inside->same_size(u)) *inside = Field(w, h);
  if (interp == Interpolation::Bicubic)
    warp_gradient_rows<4>(src, u, v, value, gx, gy, inside);
  else
    warp_gradient_rows<2>(src, u, v, value, gx, gy, inside);
}

float sample_bicubic(const Field& f, float x, float y) {
  return apply(taps_at<4>(x, y, f.width(), f.height()), f);
}

float sample(const Field& f, float x, float y, Interpolation interp) {
  if (interp == Interpolation::Bicubic) return sample_bicubic(f, x, y);
  return apply(taps_at<2>(x, y, f.width(), f.height()), f);
}

void warp_by_flow(std::span<const Field* const> src, std::span<Field* const> dst, const Field& u,
                  const Field& v, Interpolation interp, Field* inside) {
  if (src.size() != dst.size()) throw Error("warp_by_flow: sources and outputs differ in number");
  const int w = u.width(), h = u.height();
  if (!v.same_size(u)) throw Error("warp_by_flow: flow components differ in size");
  for (std::size_t i = 0; i < src.size(); ++i) {
    if (!src[i]->same_size(u)) throw Error("warp_by_flow: image and flow differ in size");
    if (!dst[i]->same_size(u)) *dst[i] = Field(w, h);
  }
  if (inside && !inside->same_size(u)) *inside = Field(w, h);
  if (interp == Interpolation::Bicubic)
    warp_rows<4>(src, dst, u, v, inside);
  else
    warp_rows<2>(src, dst, u, v, inside);
}

}  // namespace wc
