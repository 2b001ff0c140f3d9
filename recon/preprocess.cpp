// Preprocessing before shape-from-shading (thesis Sections 3.1-3.2): crop to the water,
// luminance in [0,1], Gaussian low-pass (separable, clamp-to-edge borders).
#include "recon/preprocess.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "core/error.h"
#include "core/number_list.h"
#include "core/parallel.h"

namespace wc {

namespace {

std::string roi_text(const Roi& r) {
  return std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.w) + "," +
         std::to_string(r.h);
}

std::vector<float> gaussian_kernel(float sigma) {
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> k(std::size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    const double w = std::exp(-double(i) * i / (2.0 * double(sigma) * sigma));
    k[std::size_t(i + radius)] = float(w);
    sum += w;
  }
  for (float& w : k) w = float(w / sum);
  return k;
}

// One row of the low-pass's horizontal pass: each output the sum, in the kernel's order from
// 0, of k[i] times the input i - radius columns away (clamped at the borders). The interior
// columns (no clamping) are summed a kernel tap at a time over the whole span, so the loop over
// columns vectorises and each column still adds the same products in the same order.
void horizontal_row(const std::vector<float>& k, const float* __restrict src, float* __restrict dst,
                    int w) {
  const int radius = int(k.size() / 2);
  const int x0 = std::min(radius, w), x1 = std::max(x0, w - radius);
  const auto border = [&](int x) {
    float s = 0;
    for (int i = -radius; i <= radius; ++i)
      s += k[std::size_t(i + radius)] * src[std::clamp(x + i, 0, w - 1)];
    dst[x] = s;
  };
  for (int x = 0; x < x0; ++x) border(x);
  std::fill(dst + x0, dst + x1, 0.0f);
  for (std::size_t i = 0; i < k.size(); ++i) {
    const float ki = k[i];
    const float* p = src + (int(i) - radius);
    for (int x = x0; x < x1; ++x) dst[x] += ki * p[x];
  }
  for (int x = x1; x < w; ++x) border(x);
}

}  // namespace

Roi parse_roi(const std::string& text, const std::string& flag) {
  std::vector<int> v;
  if (!parse_int_list(text, v) || v.size() != 4)
    throw UsageError(flag + ": '" + text + "' is not X,Y,W,H (four non-negative integers)");
  return Roi{v[0], v[1], v[2], v[3]};
}

void check_roi(const Roi& r, int frame_w, int frame_h, const std::string& flag) {
  const std::string frame = size_text(frame_w, frame_h);
  if (r.w < kMinReconSize || r.h < kMinReconSize)
    throw UsageError(flag + ": " + roi_text(r) + " is smaller than " +
                     size_text(kMinReconSize, kMinReconSize) + " (the frame is " + frame + ")");
  if (std::int64_t(r.x) + r.w > frame_w || std::int64_t(r.y) + r.h > frame_h)
    throw UsageError(flag + ": " + roi_text(r) + " does not lie inside the " + frame + " frame");
}

Field crop(const Field& f, const Roi& r) {
  if (r.x < 0 || r.y < 0 || r.x + r.w > f.width() || r.y + r.h > f.height())
    throw Error("internal: crop " + roi_text(r) + " outside the field");
  Field out(r.w, r.h);
  for (int y = 0; y < r.h; ++y) std::copy_n(f.row(r.y + y) + r.x, r.w, out.row(y));
  return out;
}

void clamp_unit(Field& f) {
  float* d = f.data();
  for (std::size_t i = 0; i < f.size(); ++i) d[i] = std::clamp(d[i], 0.0f, 1.0f);
}

Field gaussian_lowpass(const Field& f, float sigma) {
  if (!(sigma > 0.0f) || f.empty()) return f;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int radius = int(k.size() / 2);
  const int w = f.width(), h = f.height();
  Field tmp(w, h), out(w, h);
  // Horizontal pass.
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) horizontal_row(k, f.row(y), tmp.row(y), w);
  });
  // Vertical pass, one row of output at a time (rows of the kernel's span, clamped).
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* dst = out.row(y);
      std::fill(dst, dst + w, 0.0f);
      for (int i = -radius; i <= radius; ++i) {
        const float wgt = k[std::size_t(i + radius)];
        const float* src = tmp.row(std::clamp(y + i, 0, h - 1));
        for (int x = 0; x < w; ++x) dst[x] += wgt * src[x];
      }
    }
  });
  return out;
}

std::vector<std::uint8_t> to_grey_bytes(const Field& f) {
  std::vector<std::uint8_t> b(f.size());
  const float* d = f.data();
  std::size_t i = 0;
#if defined(__AVX512F__)
  // 16 at a time, the loop below lane by lane (GCC leaves it scalar): the clamp's two selects,
  // the truncation, the half-step test, and NaN (the lanes failing x >= 0) given lround's byte.
  const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
  const __m512 scale = _mm512_set1_ps(255.0f), half = _mm512_set1_ps(0.5f);
  const __m512i nan_byte =
      _mm512_set1_epi32(std::uint8_t(std::lround(std::numeric_limits<float>::quiet_NaN())));
  const __m512i step = _mm512_set1_epi32(1);
  const __mmask16 all = 0xffff;  // the masked forms: the plain ones pass GCC 12 an "undefined"
                                 // source it warns about (the same instructions)
  for (; i + 16 <= f.size(); i += 16) {
    __m512 c = _mm512_loadu_ps(d + i);
    c = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(c, zero, _CMP_LT_OQ), c, zero);
    c = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(one, c, _CMP_LT_OQ), c, one);
    const __m512 x = _mm512_mul_ps(c, scale);
    const __mmask16 number = _mm512_cmp_ps_mask(x, zero, _CMP_GE_OQ);
    const __m512 xs = _mm512_mask_blend_ps(number, zero, x);
    __m512i r = _mm512_maskz_cvttps_epi32(all, xs);
    const __m512 rest = _mm512_sub_ps(xs, _mm512_maskz_cvtepi32_ps(all, r));
    r = _mm512_mask_add_epi32(r, _mm512_cmp_ps_mask(rest, half, _CMP_GE_OQ), r, step);
    r = _mm512_mask_blend_epi32(number, nan_byte, r);
    _mm512_mask_cvtepi32_storeu_epi8(b.data() + i, all, r);
  }
#endif
  for (; i < f.size(); ++i) {
    const float x = std::clamp(d[i], 0.0f, 1.0f) * 255.0f;
    // std::lround (halves away from zero) without the library call: for 0 <= x <= 255, x - r
    // is exact, so r + (x - r >= 0.5) is lround's result; NaN keeps lround's own.
    if (x >= 0.0f) {
      const int r = int(x);
      b[i] = std::uint8_t(r + (x - float(r) >= 0.5f ? 1 : 0));
    } else {
      b[i] = std::uint8_t(std::lround(x));
    }
  }
  return b;
}

Field from_grey_bytes(const std::vector<std::uint8_t>& bytes, int width, int height) {
  if (bytes.size() != std::size_t(width) * std::size_t(height))
    throw Error("internal: grey bytes do not match " + size_text(width, height));
  Field f(width, height);
  float* d = f.data();
  for (std::size_t i = 0; i < bytes.size(); ++i) d[i] = float(bytes[i]) / 255.0f;
  return f;
}

}  // namespace wc
