// Gaussian pyramid and flow prolongation for the coarse-to-fine Horn–Schunck method of
// Meinhardt-Llopis, Sánchez & Kondermann (IPOL 2013): each level is the finer one smoothed
// with σ = 0.6·sqrt(1/η² − 1) and resampled by η; the flow found at a level is interpolated
// to the next finer one and its vectors scaled by 1/η.
#include "recon/image_pyramid.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

std::vector<float> gaussian_kernel(float sigma) {
  const int r = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> k(std::size_t(2 * r + 1));
  double sum = 0;
  for (int i = -r; i <= r; ++i) {
    const double g = std::exp(-0.5 * double(i) * i / (double(sigma) * sigma));
    k[std::size_t(i + r)] = float(g);
    sum += g;
  }
  for (float& x : k) x = float(x / sum);
  return k;
}

}  // namespace

Field gaussian_blur(const Field& f, float sigma) {
  if (sigma <= 0.0f || f.empty()) return f;
  const std::vector<float> k = gaussian_kernel(sigma);
  const int r = int(k.size() / 2), w = f.width(), h = f.height();
  Field tmp(w, h), out(w, h);
  // Horizontal pass, then vertical; indices clamped at the borders.
  parallel_for(0, h, [&](int y0, int y1) {
    std::vector<float> padded(std::size_t(w + 2 * r));
    for (int y = y0; y < y1; ++y) {
      const float* in = f.row(y);
      for (int x = -r; x < w + r; ++x) padded[std::size_t(x + r)] = in[std::clamp(x, 0, w - 1)];
      float* o = tmp.row(y);
      for (int x = 0; x < w; ++x) {
        float acc = 0.0f;
        for (int i = 0; i <= 2 * r; ++i) acc += k[std::size_t(i)] * padded[std::size_t(x + i)];
        o[x] = acc;
      }
    }
  });
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      std::fill(o, o + w, 0.0f);
      for (int i = -r; i <= r; ++i) {
        const float* in = tmp.row(std::clamp(y + i, 0, h - 1));
        const float c = k[std::size_t(i + r)];
        for (int x = 0; x < w; ++x) o[x] += c * in[x];
      }
    }
  });
  return out;
}

float pyramid_sigma(float zoom) {
  if (!(zoom > 0.0f && zoom < 1.0f)) throw UsageError("zoom factor must lie in (0, 1)");
  return 0.6f * std::sqrt(1.0f / (zoom * zoom) - 1.0f);
}

Field resize_bilinear(const Field& f, int w, int h) {
  if (f.empty() || w <= 0 || h <= 0) throw Error("resize_bilinear: empty field or size");
  Field out(w, h);
  const float sx = float(f.width()) / float(w), sy = float(f.height()) / float(h);
  parallel_for(0, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float fy = (float(y) + 0.5f) * sy - 0.5f;
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) o[x] = f.sample((float(x) + 0.5f) * sx - 0.5f, fy);
    }
  });
  return out;
}

Field downsample(const Field& f, float zoom, int w, int h) {
  return resize_bilinear(gaussian_blur(f, pyramid_sigma(zoom)), w, h);
}

std::vector<std::pair<int, int>> pyramid_sizes(int w, int h, float zoom, int scales, int min_side) {
  if (w <= 0 || h <= 0) throw Error("pyramid_sizes: empty image");
  if (scales < 0) throw UsageError("number of scales must be >= 0");
  std::vector<std::pair<int, int>> sizes{{w, h}};
  if (scales == 1) return sizes;
  pyramid_sigma(zoom);  // validates the zoom factor
  for (;;) {
    const auto [pw, ph] = sizes.back();
    const int nw = std::max(1, int(std::lround(double(pw) * zoom)));
    const int nh = std::max(1, int(std::lround(double(ph) * zoom)));
    if (nw == pw && nh == ph) break;  // cannot shrink further
    if (scales == 0 && std::min(nw, nh) < min_side) break;
    sizes.emplace_back(nw, nh);
    if (scales > 0 && int(sizes.size()) == scales) break;
  }
  return sizes;
}

FlowField upsample_flow(const FlowField& coarse, int w, int h) {
  const float ku = float(w) / float(coarse.u.width());
  const float kv = float(h) / float(coarse.u.height());
  FlowField out{resize_bilinear(coarse.u, w, h), resize_bilinear(coarse.v, w, h)};
  for (std::size_t i = 0; i < out.u.size(); ++i) {
    out.u.data()[i] *= ku;
    out.v.data()[i] *= kv;
  }
  return out;
}

}  // namespace wc
