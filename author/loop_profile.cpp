// The loop seam's blend and its profile (see loop_profile.h).
#include "author/loop_profile.h"

#include <algorithm>
#include <cmath>

namespace wc {
namespace {

constexpr double kMaxScale = 8.0;
constexpr int kLevels = 200;      // the profile's resolution in theta
constexpr double kSlack = 0.003;  // of profiles within 0.3% of the least largest step, the
                                  // one nearest uniform

// The thesis blend: (1 - alpha) A + alpha B rescaled about its mean to the target sigma.
BlendCoefficients linear_blend(const PairStats& s, double alpha) {
  const double sd =
      std::sqrt(std::max(0.0, (1 - alpha) * (1 - alpha) * s.va + alpha * alpha * s.vb +
                                  2 * alpha * (1 - alpha) * s.cov));
  const double target = (1 - alpha) * std::sqrt(s.va) + alpha * std::sqrt(s.vb);
  const double scale = sd > 1e-12 ? std::min(target / sd, kMaxScale) : 1.0;
  return {scale * (1 - alpha), scale * alpha, (1 - alpha) * s.ma + alpha * s.mb};
}

// The centred heights of one frame, its mean and N.
struct Centred {
  std::vector<double> v;
  double mean = 0;
};
Centred centred(const Field& f) {
  Centred c;
  c.v.assign(f.data(), f.data() + f.size());
  double s = 0;
  for (double x : c.v) s += x;
  c.mean = c.v.empty() ? 0 : s / double(c.v.size());
  for (double& x : c.v) x -= c.mean;
  return c;
}
double dot(const Centred& a, const Centred& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.v.size(); ++k) s += a.v[k] * b.v[k];
  return a.v.empty() ? 0 : s / double(a.v.size());
}

// What the steps X_{i-1} -> X_i need: the pair statistics of i, and the products of pair i's
// centred frames with pair i-1's (a = A, b = B; pair 0 is A_0 alone).
struct StepTerms {
  PairStats s;
  double aa = 0, ab = 0, ba = 0, bb = 0;  // <a_i, a_{i-1}>, <a_i, b_{i-1}>, <b_i, a_{i-1}>, ...
};

class Profile {
 public:
  explicit Profile(std::vector<StepTerms> t) : t_(std::move(t)), kappa2_(t_.size(), 1.0) {}
  int K() const { return int(t_.size()) - 1; }

  // Pair i's blend at theta (pair 0: A_0 itself).
  BlendCoefficients at(int i, double theta) const {
    if (i == 0) return {1, 0, t_[0].s.ma};
    return loop_blend_coefficients(t_[std::size_t(i)].s, theta);
  }
  // Mean squared difference X_i(theta) - X_{i-1}(theta_prev), times kappa_i^2.
  double step2(int i, double theta_prev, double theta) const {
    return step2(i, at(i - 1, theta_prev), at(i, theta));
  }
  double step2(int i, const BlendCoefficients& p, const BlendCoefficients& c) const {
    const PairStats &sp = t_[std::size_t(i - 1)].s, &sc = t_[std::size_t(i)].s;
    const StepTerms& x = t_[std::size_t(i)];
    const double d =
        c.ca * c.ca * sc.va + c.cb * c.cb * sc.vb + 2 * c.ca * c.cb * sc.cov + p.ca * p.ca * sp.va +
        p.cb * p.cb * sp.vb + 2 * p.ca * p.cb * sp.cov -
        2 * (c.ca * p.ca * x.aa + c.ca * p.cb * x.ab + c.cb * p.ca * x.ba + c.cb * p.cb * x.bb) +
        (c.mu - p.mu) * (c.mu - p.mu);
    return kappa2_[std::size_t(i)] * std::max(0.0, d);
  }
  // kappa_i: the ratio of step i's mean |difference| to its RMS difference, so that the steps
  // weighed are the mean |dh| a viewer's steps are measured in (docs/authoring_ops.md).
  void set_kappa(const std::vector<double>& kappa) {
    for (std::size_t i = 0; i < kappa2_.size() && i < kappa.size(); ++i)
      kappa2_[i] = kappa[i] * kappa[i];
  }
  // The monotone profile on the levels j/G: the least largest step W (dynamic programming
  // along the chain of steps, each depending on two neighbouring thetas only), then, of the
  // profiles whose steps are all within (1 + slack) W, the one nearest the uniform
  // theta_i = i/K (least sum of squared differences; the same programme with W as a bound).
  std::vector<double> minimax(int G, double slack) const {
    const int n = K();
    std::vector<BlendCoefficients> cf(std::size_t(n + 1) * (G + 1));  // pair i at level j
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= G; ++j) cf[std::size_t(i) * (G + 1) + j] = at(i, double(j) / G);
    auto st = [&](int i, int k, int j) {  // step i from level k to level j
      return std::sqrt(
          step2(i, cf[std::size_t(i - 1) * (G + 1) + k], cf[std::size_t(i) * (G + 1) + j]));
    };
    // Pass 1: W. Pass 2: nearest uniform within the bound.
    std::vector<double> cur(std::size_t(G) + 1), prev(std::size_t(G) + 1);
    constexpr double kNone = 1e300;
    prev.assign(prev.size(), kNone);
    prev[0] = 0;
    for (int i = 1; i <= n; ++i) {
      for (int j = 0; j <= G; ++j) {
        cur[std::size_t(j)] = kNone;
        if (i == n && j != G) continue;
        for (int k = 0; k <= j; ++k)
          if (prev[std::size_t(k)] < kNone)
            cur[std::size_t(j)] =
                std::min(cur[std::size_t(j)], std::max(prev[std::size_t(k)], st(i, k, j)));
      }
      std::swap(prev, cur);
    }
    const double bound = prev[std::size_t(G)] * (1 + slack);
    std::vector<std::vector<int>> from(std::size_t(n) + 1,
                                       std::vector<int>(std::size_t(G) + 1, -1));
    prev.assign(prev.size(), kNone);
    prev[0] = 0;
    for (int i = 1; i <= n; ++i) {
      for (int j = 0; j <= G; ++j) {
        cur[std::size_t(j)] = kNone;
        if (i == n && j != G) continue;
        const double d = double(j) / G - double(i) / n;
        for (int k = 0; k <= j; ++k)
          if (prev[std::size_t(k)] < kNone && st(i, k, j) <= bound &&
              prev[std::size_t(k)] + d * d < cur[std::size_t(j)]) {
            cur[std::size_t(j)] = prev[std::size_t(k)] + d * d;
            from[std::size_t(i)][std::size_t(j)] = k;
          }
      }
      std::swap(prev, cur);
    }
    std::vector<double> th(std::size_t(n) + 1, 0.0);
    for (int i = n, j = G; i >= 1; j = from[std::size_t(i)][std::size_t(j)], --i) {
      if (j < 0) return {};  // no path (steps not finite)
      th[std::size_t(i)] = double(j) / G;
    }
    th[std::size_t(n)] = 1;
    return th;
  }

 private:
  std::vector<StepTerms> t_;
  std::vector<double> kappa2_;
};

}  // namespace

BlendCoefficients loop_blend_coefficients(const PairStats& s, double theta) {
  const double sa = std::sqrt(std::max(0.0, s.va)), sb = std::sqrt(std::max(0.0, s.vb));
  if (sa < 1e-12 || sb < 1e-12) return linear_blend(s, theta);
  const double phi = std::acos(std::clamp(s.cov / (sa * sb), -1.0, 1.0));
  if (phi < 1e-4 || phi > M_PI - 1e-3) return linear_blend(s, theta);
  const double p = std::sin((1 - theta) * phi) / std::sin(phi);
  const double q = std::sin(theta * phi) / std::sin(phi);
  const double target = (1 - theta) * sa + theta * sb;
  return {target * p / sa, target * q / sb, (1 - theta) * s.ma + theta * s.mb};
}

namespace {

// One pass over the heights of the seam's 2K + 1 frames (four held at a time): the terms of
// every step, and for the profile th each step's mean |difference| and RMS difference.
struct SeamPass {
  std::vector<StepTerms> terms;
  std::vector<double> l1, rms;  // [i]: the step X_{i-1} -> X_i, i = 1..K
};
SeamPass seam_pass(const PatchSource& src, int K, const std::vector<double>& th) {
  const int T = src.frames();
  SeamPass r;
  r.terms.resize(std::size_t(K) + 1);
  r.l1.assign(std::size_t(K) + 1, 0.0);
  r.rms.assign(std::size_t(K) + 1, 0.0);
  PatchFrame scratch;
  Centred pa = centred(src.frame_view(T - K, scratch).height), pb;
  r.terms[0].s.ma = pa.mean;
  r.terms[0].s.va = dot(pa, pa);
  std::vector<double> prev(pa.v.size()), cur(pa.v.size());
  for (std::size_t k = 0; k < prev.size(); ++k) prev[k] = pa.v[k] + pa.mean;  // X_0 = A_0
  for (int i = 1; i <= K; ++i) {
    Centred a = centred(src.frame_view(T - K + i, scratch).height);
    Centred b = centred(src.frame_view(i, scratch).height);
    StepTerms& x = r.terms[std::size_t(i)];
    x.s = {a.mean, b.mean, dot(a, a), dot(b, b), dot(a, b)};
    x.aa = dot(a, pa);
    x.ba = dot(b, pa);
    x.ab = i > 1 ? dot(a, pb) : 0.0;
    x.bb = i > 1 ? dot(b, pb) : 0.0;
    const BlendCoefficients c = loop_blend_coefficients(x.s, th[std::size_t(i)]);
    double l1 = 0, ss = 0;
    for (std::size_t k = 0; k < cur.size(); ++k) {
      cur[k] = c.ca * a.v[k] + c.cb * b.v[k] + c.mu;
      const double d = cur[k] - prev[k];
      l1 += std::fabs(d);
      ss += d * d;
    }
    const double n = cur.empty() ? 1.0 : double(cur.size());
    r.l1[std::size_t(i)] = l1 / n;
    r.rms[std::size_t(i)] = std::sqrt(ss / n);
    std::swap(prev, cur);
    pa = std::move(a);
    pb = std::move(b);
  }
  return r;
}

double largest(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}

}  // namespace

std::vector<double> loop_blend_profile(const PatchSource& src, int K) {
  std::vector<double> uniform(std::size_t(K) + 1);
  for (int i = 0; i <= K; ++i) uniform[std::size_t(i)] = double(i) / K;
  if (K < 2) return uniform;
  // The minimax profile of the RMS steps of the quadratic form, each weighed by that step's
  // mean |dh| / RMS as last measured; three rounds, each measured by a pass over the frames,
  // and the profile whose largest mean |dh| step is least kept (the uniform one if none is
  // better).
  SeamPass m = seam_pass(src, K, uniform);
  Profile p(m.terms);
  std::vector<double> best = uniform;
  double best_worst = largest(m.l1);
  for (int round = 0; round < 3; ++round) {
    std::vector<double> kappa(m.l1.size(), 1.0);
    for (std::size_t i = 1; i < kappa.size(); ++i)
      if (m.rms[i] > 0) kappa[i] = m.l1[i] / m.rms[i];
    p.set_kappa(kappa);
    const std::vector<double> th = p.minimax(kLevels, kSlack);
    if (th.empty()) break;
    m = seam_pass(src, K, th);
    if (largest(m.l1) < best_worst) best = th, best_worst = largest(m.l1);
  }
  return best;
}

}  // namespace wc
