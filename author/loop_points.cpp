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
  s_.assign(std::size_t(n_), 0.0);
  for (int t = 0; t < n_; ++t) {
    const float* f = sig[std::size_t(t)].data();
    auto rms = [&](std::size_t from, std::size_t to) {  // about the mean of each plane
      double ss = 0;
      for (std::size_t p0 = from; p0 < to; p0 += plane) {
        double m = 0;
        for (std::size_t k = 0; k < plane; ++k) m += f[p0 + k];
        m /= double(plane);
        for (std::size_t k = 0; k < plane; ++k) ss += (f[p0 + k] - m) * (f[p0 + k] - m);
      }
      return std::sqrt(ss / double(to - from));
    };
    const double a = mh > 0 ? rms(0, plane) / mh : 0.0;
    const double b = muv > 0 ? rms(plane, 3 * plane) / muv : 0.0;
    const int parts = (mh > 0) + (muv > 0);
    s_[std::size_t(t)] = parts ? (a + b) / parts : 0.0;
  }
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
  constexpr double kOrdinary = 0.1;  // as author/loop_profile.cpp: within 10% of m is ordinary
  // Blended frame i takes A at time s = v i of the end block (A_0 = frame a-1+L-K) and B at
  // time r = K - v (K - i) of the start block (B_k = frame a-1+k), at theta_i = i/K. The step
  // into frame i, at the step's middle (times s, r and theta at i - 1/2, the pair's frames the
  // nearest whole ones): motion m^2 = v^2 (p^2 dA^2 + q^2 dB^2 + 2 p q cos(Phi) dA dB) (the
  // blend's weights p = sin((1 - theta) Phi) / sin(Phi), q = sin(theta Phi) / sin(Phi) on the
  // blocks' steps dA, dB, correlated as the pair is), turn Phi S / K, in quadrature.
  const int n = d.frames(), a0 = a - 1 + L - K, b0 = a - 1;
  const auto own = [&](int f) {  // the step f -> f + 1 (or into f at the clip's end)
    return f + 1 <= n ? d(f, f + 1) : (f >= 2 ? d(f - 1, f) : 0.0);
  };
  // m as the blend takes it: the median step over the end block and the 16 frames before it,
  // the start block and the 16 frames after it, within the loop's frames a..a+L-1.
  constexpr int kAround = 16;
  std::vector<double> steps;
  for (int f = std::max(a, a0 - kAround); f < a - 1 + L; ++f) steps.push_back(d(f, f + 1));
  for (int f = a; f < std::min(a - 1 + L, b0 + K + 1 + kAround); ++f) steps.push_back(d(f, f + 1));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double m = steps[steps.size() / 2];
  // The largest |step - m| - 0.1 m at speed v, and the largest |step - 1| (from the clip's
  // median step).
  const auto departure = [&](double v, double* from_median) {
    double dep = 0, glob = 0;
    for (int i = 1; i <= K; ++i) {
      const double h = i - 0.5, s = v * h, r = K - v * (K - h), th = h / K;
      const int A = a0 + std::clamp(int(std::lround(s)), 0, K);
      const int B = b0 + std::clamp(int(std::lround(r)), 1, K);
      const double sa = d.spread(A), sb = d.spread(B), dab = d(A, B);
      const double c = sa > 0 && sb > 0
                           ? std::clamp((sa * sa + sb * sb - dab * dab) / (2 * sa * sb), -1.0, 1.0)
                           : 1.0;
      const double phi = std::acos(c);
      const double p = phi > 1e-4 ? std::sin((1 - th) * phi) / std::sin(phi) : 1 - th;
      const double q = phi > 1e-4 ? std::sin(th * phi) / std::sin(phi) : th;
      const double da = own(a0 + std::clamp(int(std::floor(s)), 0, K - 1));
      const double db = own(b0 + std::clamp(int(std::floor(r)), 1, K));
      const double motion2 =
          v * v * std::max(0.0, p * p * da * da + q * q * db * db + 2 * p * q * c * da * db);
      const double turn = phi * 0.5 * (sa + sb) / K;
      const double step = std::sqrt(motion2 + turn * turn);
      dep = std::max(dep, std::fabs(step - m) - kOrdinary * m);
      glob = std::max(glob, std::fabs(step - 1));
    }
    *from_median = glob;
    return dep;
  };
  // The speed as the blend chooses it: the least largest departure beyond 10% of m, ties (1%
  // of m) the faster.
  constexpr int kSpeeds = 20;
  double dep[kSpeeds + 1], glob[kSpeeds + 1], least = 1e300;
  for (int k = 0; k <= kSpeeds; ++k)
    least = std::min(least, dep[k] = departure(1.0 - double(k) / kSpeeds, &glob[k]));
  int k = 0;
  while (dep[k] > least + 0.01 * m) ++k;
  const int b = b0 + K;  // the wrap: B_K -> B_{K+1}, an ordinary step of the source
  const double wrap = b + 1 <= n ? d(b, b + 1) : 1.0;
  return std::max(glob[k], std::fabs(wrap - 1));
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
  // them whose blend's steps are predicted nearest ordinary ones (least blend_step_cost).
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
