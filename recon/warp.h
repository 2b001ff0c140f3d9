// Interpolation and warping for coarse-to-fine optical flow (the warping step of
// Meinhardt-Llopis, Sánchez & Kondermann, "Horn–Schunck Optical Flow with a Multi-Scale
// Strategy", IPOL 2013): an image sampled at x + u(x), y + v(x).
#pragma once
#include <span>

#include "core/field.h"

namespace wc {

enum class Interpolation { Bilinear, Bicubic };

// Keys cubic convolution (a = −0.5); pixel (i, j) has its centre at (i, j); the border
// replicates the nearest pixel (neighbours outside the field are clamped).
float sample_bicubic(const Field& f, float x, float y);
float sample(const Field& f, float x, float y, Interpolation interp);

// dst[i](x, y) = src[i](x + u(x, y), y + v(x, y)) for every source (all the flow's size; the
// interpolation weights are shared). inside, when not null, gets 1 where the displaced point
// lies in the image ([0, W−1] × [0, H−1]) and 0 where it falls outside.
void warp_by_flow(std::span<const Field* const> src, std::span<Field* const> dst, const Field& u,
                  const Field& v, Interpolation interp, Field* inside = nullptr);

// value(x, y) = I(p), (gx, gy)(x, y) = ∇I(p) at p = (x + u, y + v): the interpolant and its
// exact derivatives (for bicubic, of the Keys kernel) from one set of taps.
void warp_with_gradient(const Field& src, const Field& u, const Field& v, Interpolation interp,
                        Field& value, Field& gx, Field& gy, Field* inside = nullptr);

}  // namespace wc
