// Automatic loop points: frame distances and the seam search (see loop_points.h).
#include "author/loop_points.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

constexpr int kSignature = 48;  // the signature's largest side

// Box-filtered heights, u and v of one frame: three planes of sw x sh.
void signature(const PatchFrame& f, int sw, int sh, std::vector<float>& out) {
  const int w = f.width(), h = f.rows();
  out.assign(std::size_t(3) * sw * sh, 0.0f);
  const Field* ch[3] = {&f.height, &f.u, &f.v};
  for (int c = 0; c < 3; ++c)
    for (int j = 0; j < sh; ++j) {
      const int y0 = j * h / sh, y1 = std::max(y0 + 1, (j + 1) * h / sh);
      for (int i = 0; i < sw; ++i) {
        const int x0 = i * w / sw, x1 = std::max(x0 + 1, (i + 1) * w / sw);
        double s = 0;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) s += (*ch[c])(x, y);
        out[(std::size_t(c) * sh + j) * sw + i] = float(s / ((x1 - x0) * (y1 - y0)));
      }
    }
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

FrameDistances::FrameDistances(const PatchSource& src) : n_(src.frames()) {
  const int w = src.width(), h = src.height();
  const int sw = std::min(w, kSignature), sh = std::min(h, kSignature);
  const std::size_t plane = std::size_t(sw) * sh;
  std::vector<std::vector<float>> sig(static_cast<std::size_t>(n_));
  PatchFrame scratch;
  for (int t = 1; t <= n_; ++t)
    signature(src.frame_view(t, scratch), sw, sh, sig[std::size_t(t - 1)]);
  std::vector<double> dh(std::size_t(n_) * n_, 0.0), duv(std::size_t(n_) * n_, 0.0);
  parallel_for(0, n_, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i)
      for (int j = i + 1; j < n_; ++j) {
        const float *a = sig[std::size_t(i)].data(), *b = sig[std::size_t(j)].data();
        double sh2 = 0, suv = 0;
        for (std::size_t k = 0; k < plane; ++k) sh2 += double(a[k] - b[k]) * (a[k] - b[k]);
        for (std::size_t k = plane; k < 3 * plane; ++k) suv += double(a[k] - b[k]) * (a[k] - b[k]);
        dh[std::size_t(i) * n_ + j] = std::sqrt(sh2 / plane);
        duv[std::size_t(i) * n_ + j] = std::sqrt(suv / (2 * plane));
      }
  });
  std::vector<double> ch, cuv;
  for (int i = 0; i + 1 < n_; ++i) {
    ch.push_back(dh[std::size_t(i) * n_ + i + 1]);
    cuv.push_back(duv[std::size_t(i) * n_ + i + 1]);
  }
  const double mh = median_of(ch), muv = median_of(cuv);
  d_.assign(std::size_t(n_) * n_, 0.0);
  for (int i = 0; i < n_; ++i)
    for (int j = i + 1; j < n_; ++j) {
      const std::size_t k = std::size_t(i) * n_ + j;
      const double a = mh > 0 ? dh[k] / mh : 0.0, b = muv > 0 ? duv[k] / muv : 0.0;
      const int parts = (mh > 0) + (muv > 0);
      const double d = parts ? (a + b) / parts : 0.0;
      d_[k] = d_[std::size_t(j) * n_ + i] = d;
    }
}

double seam_cost(const FrameDistances& d, int start, int length, int overlap) {
  double s = 0;
  for (int i = 1; i <= overlap; ++i) s += d(start - 1 + length - overlap + i, start - 1 + i);
  return s / overlap;
}

double blend_step_cost(const FrameDistances& d, int a, int L, int K) {
  // Output frame X_i = s_i ((1 - alpha_i) A_i + alpha_i B_i), A_i = a-1+L-K+i, B_i = a-1+i;
  // X_0 = A_0 (the last plain frame), X_K = B_K, then the wrap to B_{K+1}. The step X_{i-1}
  // -> X_i, its parts taken as independent (added in quadrature), at the step's mean alpha:
  // s^2 ((1-alpha)^2 D(A_{i-1}, A_i)^2 + alpha^2 D(B_{i-1}, B_i)^2 + (D(A_i, B_i) / K)^2),
  // s^2 = 1 / ((1-alpha)^2 + alpha^2) the damping correction of independent blocks.
  const int n = d.frames();
  double worst = 0;
  for (int i = 1; i <= K; ++i) {
    const int A = a - 1 + L - K + i, B = a - 1 + i;
    const double al = (i - 0.5) / K;
    const double s2 = 1 / ((1 - al) * (1 - al) + al * al);
    const double da = d(A - 1, A);
    const double db = B >= 2 ? d(B - 1, B) : (B + 1 <= n ? d(B, B + 1) : 0.0);
    const double dx = d(A, B) / K;
    worst = std::max(worst, s2 * ((1 - al) * (1 - al) * da * da + al * al * db * db + dx * dx));
  }
  const int b = a - 1 + K;  // the wrap: B_K -> B_{K+1}, an ordinary step of the source
  const double wrap = b + 1 <= n ? d(b, b + 1) : 0.0;
  return std::max(std::sqrt(worst), wrap);
}

LoopChoice choose_loop(const FrameDistances& d, const LoopSearch& q) {
  const int n = d.frames();
  // Prefix sums along each diagonal: P[g][m] = sum of D(k + g, k) for k = 1..m, so the mean
  // distance of any (start, length, K) is one difference.
  std::vector<std::vector<double>> P(static_cast<std::size_t>(n));
  for (int g = 1; g < n; ++g) {
    auto& p = P[std::size_t(g)];
    p.assign(std::size_t(n - g) + 1, 0.0);
    for (int m = 1; m <= n - g; ++m) p[std::size_t(m)] = p[std::size_t(m - 1)] + d(m + g, m);
  }
  // The kBest candidates of least mean distance (a heap, worst on top), then the one of
  // them whose blend has the smallest worst step.
  constexpr std::size_t kBest = 4096;
  auto by_distance = [](const LoopChoice& x, const LoopChoice& y) {
    if (std::fabs(x.distance - y.distance) > 1e-6) return x.distance < y.distance;
    if (x.length != y.length) return x.length > y.length;
    if (x.overlap != y.overlap) return x.overlap > y.overlap;
    return x.start < y.start;
  };
  std::vector<LoopChoice> heap;
  for (int K = q.min_overlap; K <= q.max_overlap; ++K)
    for (int L = std::max(2 * K, q.min_frames + K); L <= n; ++L) {
      const int g = L - K;  // pairs (a - 1 + i + g, a - 1 + i)
      const auto& p = P[std::size_t(g)];
      for (int a = 1; a + L - 1 <= n; ++a) {
        LoopChoice c;
        c.start = a, c.length = L, c.overlap = K, c.automatic = true;
        c.distance = (p[std::size_t(a - 1 + K)] - p[std::size_t(a - 1)]) / K;
        if (heap.size() < kBest) {
          heap.push_back(c);
          std::push_heap(heap.begin(), heap.end(), by_distance);
        } else if (by_distance(c, heap.front())) {
          std::pop_heap(heap.begin(), heap.end(), by_distance);
          heap.back() = c;
          std::push_heap(heap.begin(), heap.end(), by_distance);
        }
      }
    }
  if (heap.empty())
    throw Error("no loop of " + std::to_string(q.min_frames) + "+ frames with an overlap of " +
                std::to_string(q.min_overlap) + "-" + std::to_string(q.max_overlap) +
                " frames fits the patch's " + std::to_string(n) + " frames");
  LoopChoice best;
  bool found = false;
  for (LoopChoice& c : heap) {
    c.cost = blend_step_cost(d, c.start, c.length, c.overlap);
    // Costs within 1e-6 (float signatures' rounding) are ties.
    if (!found || c.cost < best.cost - 1e-6 || (c.cost <= best.cost + 1e-6 && by_distance(c, best)))
      best = c, found = true;
  }
  return best;
}

}  // namespace wc
