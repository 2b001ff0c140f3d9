// The loop seam's blend, its speed and its profile (see loop_profile.h).
#include "author/loop_profile.h"

#include <algorithm>
#include <cmath>

namespace wc {
namespace {

constexpr double kMaxScale = 8.0;
constexpr int kCoarseLevels = 50;   // the profile's resolution in theta while v is searched
constexpr int kLevels = 200;        // and for the chosen v
constexpr int kSpeeds = 20;         // v = 1, 0.95, .., 0
constexpr double kSlack = 0.003;    // of profiles within 0.3% of m of the best, the one
                                    // nearest uniform
constexpr double kSpeedTie = 0.01;  // speeds within 1% of m of the best: the faster
constexpr double kOrdinary = 0.1;   // steps within 10% of m are ordinary ones
constexpr int kAround = 16;         // frames beyond the blocks whose steps give m
constexpr std::size_t kMaxSamples = std::size_t(1) << 22;  // sampled heights, all frames

// The thesis blend: (1 - alpha) A + alpha B rescaled about its mean to the target sigma.
BlendCoefficients linear_blend(const PairStats& s, double alpha) {
  const double sd =
      std::sqrt(std::max(0.0, (1 - alpha) * (1 - alpha) * s.va + alpha * alpha * s.vb +
                                  2 * alpha * (1 - alpha) * s.cov));
  const double target = (1 - alpha) * std::sqrt(s.va) + alpha * std::sqrt(s.vb);
  const double scale = sd > 1e-12 ? std::min(target / sd, kMaxScale) : 1.0;
  return {scale * (1 - alpha), scale * alpha, (1 - alpha) * s.ma + alpha * s.mb};
}

// A whole time within 1e-9 is that frame.
double snapped(double x) {
  const double r = std::round(x);
  return std::fabs(x - r) < 1e-9 ? r : x;
}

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

SeamPlace LoopSeam::place(int i) const {
  const int K = overlap();
  SeamPlace p;
  p.s = snapped(speed * i);
  p.r = snapped(K - speed * (K - i));
  p.theta = theta[std::size_t(i)];
  return p;
}

SeamFrames seam_frames(int T, int K, const SeamPlace& p) {
  SeamFrames f;
  const int j = std::clamp(int(std::floor(p.s)), 0, K);
  const int k = std::clamp(int(std::floor(p.r)), 1, K);
  f.fa = j < K ? std::clamp(p.s - j, 0.0, 1.0) : 0.0;
  f.fb = k < K ? std::clamp(p.r - k, 0.0, 1.0) : 0.0;
  f.frame[0] = T - K + j;
  f.frame[1] = f.fa > 0 ? T - K + j + 1 : f.frame[0];
  f.frame[2] = k;
  f.frame[3] = f.fb > 0 ? k + 1 : k;
  return f;
}

SeamWeights seam_weights(const SeamFrameStats& st, double fa, double fb, double theta) {
  const auto pair = [&](int x, int y) {
    return PairStats{st.m[x], st.m[y], st.c[x][x], st.c[y][y], st.c[x][y]};
  };
  const BlendCoefficients a = loop_blend_coefficients(pair(0, 1), fa);
  const BlendCoefficients b = loop_blend_coefficients(pair(2, 3), fb);
  const double wa[2] = {a.ca, a.cb}, wb[2] = {b.ca, b.cb};
  PairStats s;
  s.ma = a.mu, s.mb = b.mu;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y) {
      s.va += wa[x] * wa[y] * st.c[x][y];
      s.vb += wb[x] * wb[y] * st.c[2 + x][2 + y];
      s.cov += wa[x] * wb[y] * st.c[x][2 + y];
    }
  const BlendCoefficients x = loop_blend_coefficients(s, theta);
  SeamWeights w;
  w.w[0] = x.ca * a.ca, w.w[1] = x.ca * a.cb, w.w[2] = x.cb * b.ca, w.w[3] = x.cb * b.cb;
  w.mu = x.mu;
  return w;
}

namespace {

// The heights of the seam's 2K + 2 frames (A_0..A_K, then B_1..B_{K+1}) on a lattice, centred
// on their own means, and their inner products.
class SampledSeam {
 public:
  SampledSeam(const PatchSource& src, int K) : T_(src.frames()), K_(K), n_(2 * K + 2) {
    const int w = src.width(), h = src.height();
    int stride = 1;
    while (std::size_t(n_) * std::size_t((w + stride - 1) / stride) * ((h + stride - 1) / stride) >
           kMaxSamples)
      ++stride;
    stride_ = stride;
    PatchFrame scratch;
    f_.resize(std::size_t(n_));
    m_.resize(std::size_t(n_));
    for (int q = 0; q < n_; ++q) {
      const Field& f = src.frame_view(frame_of(q), scratch).height;
      auto& v = f_[std::size_t(q)];
      for (int y = 0; y < h; y += stride)
        for (int x = 0; x < w; x += stride) v.push_back(f(x, y));
      double s = 0;
      for (float x : v) s += x;
      m_[std::size_t(q)] = v.empty() ? 0 : s / double(v.size());
      for (float& x : v) x = float(x - m_[std::size_t(q)]);
    }
    g_.assign(std::size_t(n_) * n_, 0.0);
    const std::size_t N = f_[0].size();
    for (int a = 0; a < n_; ++a)
      for (int b = a; b < n_; ++b) {
        double s = 0;
        const float *x = f_[std::size_t(a)].data(), *y = f_[std::size_t(b)].data();
        for (std::size_t k = 0; k < N; ++k) s += double(x[k]) * y[k];
        g_[std::size_t(a) * n_ + b] = g_[std::size_t(b) * n_ + a] = N ? s / double(N) : 0.0;
      }
  }
  int K() const { return K_; }
  int stride() const { return stride_; }
  // Local index of a source frame (A_0..A_K are 0..K, B_k is K + k).
  int index(int frame) const { return frame >= T_ - K_ ? frame - (T_ - K_) : K_ + frame; }
  int frame_of(int q) const { return q <= K_ ? T_ - K_ + q : q - K_; }
  double gram(int a, int b) const { return g_[std::size_t(a) * n_ + b]; }
  double mean(int q) const { return m_[std::size_t(q)]; }
  const std::vector<float>& heights(int q) const { return f_[std::size_t(q)]; }

 private:
  int T_, K_, n_, stride_ = 1;
  std::vector<std::vector<float>> f_;
  std::vector<double> m_, g_;
};

// A frame of the seam as a combination of the sampled frames: sum w[n] f[idx[n]] + mu.
struct Combo {
  int idx[4] = {0, 0, 0, 0};
  double w[4] = {1, 0, 0, 0};
  double mu = 0;
};

// What a place is, in the sampled frames.
Combo combo_at(const SampledSeam& s, int T, const SeamPlace& p) {
  const SeamFrames f = seam_frames(T, s.K(), p);
  SeamFrameStats st;
  Combo c;
  for (int n = 0; n < 4; ++n) c.idx[n] = s.index(f.frame[n]);
  for (int a = 0; a < 4; ++a) {
    st.m[a] = s.mean(c.idx[a]);
    for (int b = 0; b < 4; ++b) st.c[a][b] = s.gram(c.idx[a], c.idx[b]);
  }
  const SeamWeights w = seam_weights(st, f.fa, f.fb, p.theta);
  for (int n = 0; n < 4; ++n) c.w[n] = w.w[n];
  c.mu = w.mu;
  return c;
}

// RMS difference of two combinations, from the inner products.
double rms_step(const SampledSeam& s, const Combo& x, const Combo& y) {
  double d = (x.mu - y.mu) * (x.mu - y.mu);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      d += x.w[a] * x.w[b] * s.gram(x.idx[a], x.idx[b]) +
           y.w[a] * y.w[b] * s.gram(y.idx[a], y.idx[b]) -
           2 * x.w[a] * y.w[b] * s.gram(x.idx[a], y.idx[b]);
  return std::sqrt(std::max(0.0, d));
}

// Mean |difference| and RMS difference of two combinations on the samples.
struct Measured {
  double l1 = 0, rms = 0;
};
Measured measure(const SampledSeam& s, const Combo& x, const Combo& y) {
  const std::size_t N = s.heights(0).size();
  double l1 = 0, ss = 0;
  for (std::size_t k = 0; k < N; ++k) {
    double d = x.mu - y.mu;
    for (int n = 0; n < 4; ++n)
      d += x.w[n] * s.heights(x.idx[n])[k] - y.w[n] * s.heights(y.idx[n])[k];
    l1 += std::fabs(d);
    ss += d * d;
  }
  return N ? Measured{l1 / double(N), std::sqrt(ss / double(N))} : Measured{};
}

double median_of(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The median mean |dh| of the source's steps around the seam, sampled on the seam's lattice:
// frames T - K - kAround..T (the plain frames before the seam and the end block) and
// 1..K + 1 + kAround (the start block and the plain frames after the wrap): the ordinary step
// the seam's steps are to match (the blocks' own 2K steps alone are too few: the pot's K = 4
// seam slowed to 0.9 against them, and is at full speed against these).
double ordinary_step(const PatchSource& src, int K, int stride) {
  const int T = src.frames(), w = src.width(), h = src.height();
  std::vector<double> l1;
  std::vector<float> prev, cur;
  PatchFrame scratch;
  auto run = [&](int from, int to) {
    prev.clear();
    for (int t = from; t <= to; ++t) {
      const Field& f = src.frame_view(t, scratch).height;
      cur.clear();
      for (int y = 0; y < h; y += stride)
        for (int x = 0; x < w; x += stride) cur.push_back(f(x, y));
      if (!prev.empty()) {
        double s = 0;
        for (std::size_t k = 0; k < cur.size(); ++k) s += std::fabs(cur[k] - prev[k]);
        l1.push_back(s / double(cur.size()));
      }
      std::swap(prev, cur);
    }
  };
  run(std::max(1, T - K - kAround), T);
  run(1, std::min(T, K + 1 + kAround));
  return median_of(l1);
}

// The ordinary step m, and the median ratio of mean |dh| to RMS of the blocks' own steps
// A_{j-1} -> A_j and B_k -> B_{k+1}.
struct OwnSteps {
  double m = 0, kappa = 1;
};
OwnSteps own_steps(const SampledSeam& s, double m) {
  std::vector<double> ratio;
  const int K = s.K();
  auto add = [&](int a, int b) {
    Combo x, y;
    x.idx[0] = a, x.mu = s.mean(a), y.idx[0] = b, y.mu = s.mean(b);
    const Measured m = measure(s, x, y);
    if (m.rms > 0) ratio.push_back(m.l1 / m.rms);
  };
  for (int j = 1; j <= K; ++j) add(j - 1, j);
  for (int k = 1; k <= K; ++k) add(K + k, K + k + 1);
  OwnSteps o;
  o.m = m;
  if (!ratio.empty()) o.kappa = median_of(ratio);
  return o;
}

// One candidate: a speed, its profile and the measured mean |dh| of each step (1..K).
struct Candidate {
  LoopSeam seam;
  std::vector<double> l1, rms;
  double departure = 1e300;  // largest |l1 - m|
};

// The monotone profile on the levels j/G at speed v of least largest |kappa_i rms_i - m|
// (dynamic programming along the chain of steps, each depending on two neighbouring thetas
// only), then, of the profiles within kSlack m of that, the one nearest the uniform
// theta_i = i/K (least sum of squared differences).
std::vector<double> profile(const SampledSeam& s, int T, double v, int G, double m,
                            const std::vector<double>& kappa) {
  const int K = s.K();
  std::vector<Combo> cf(std::size_t(K + 1) * (G + 1));  // frame i at level j
  LoopSeam seam;
  seam.speed = v;
  seam.theta.assign(std::size_t(K) + 1, 0.0);
  for (int i = 0; i <= K; ++i)
    for (int j = 0; j <= G; ++j) {
      seam.theta[std::size_t(i)] = double(j) / G;
      cf[std::size_t(i) * (G + 1) + j] = combo_at(s, T, seam.place(i));
    }
  auto cost = [&](int i, int k, int j) {  // step i from level k to level j
    return std::fabs(kappa[std::size_t(i)] * rms_step(s, cf[std::size_t(i - 1) * (G + 1) + k],
                                                      cf[std::size_t(i) * (G + 1) + j]) -
                     m);
  };
  std::vector<float> cost_of(std::size_t(K + 1) * (G + 1) * (G + 1), -1.0f);  // each step once
  auto cached = [&](int i, int k, int j) {
    float& c = cost_of[(std::size_t(i) * (G + 1) + k) * (G + 1) + j];
    if (c < 0) c = float(cost(i, k, j));
    return double(c);
  };
  constexpr double kNone = 1e300;
  std::vector<double> cur(std::size_t(G) + 1), prev(std::size_t(G) + 1, kNone);
  prev[0] = 0;  // theta_0 = 0: frame A_0
  for (int i = 1; i <= K; ++i) {
    for (int j = 0; j <= G; ++j) {
      cur[std::size_t(j)] = kNone;
      if (i == K && j != G) continue;
      for (int k = 0; k <= j; ++k)
        if (prev[std::size_t(k)] < kNone)
          cur[std::size_t(j)] =
              std::min(cur[std::size_t(j)], std::max(prev[std::size_t(k)], cached(i, k, j)));
    }
    std::swap(prev, cur);
  }
  const double bound = prev[std::size_t(G)] + kSlack * m;
  std::vector<std::vector<int>> from(std::size_t(K) + 1, std::vector<int>(std::size_t(G) + 1, -1));
  prev.assign(prev.size(), kNone);
  prev[0] = 0;
  for (int i = 1; i <= K; ++i) {
    for (int j = 0; j <= G; ++j) {
      cur[std::size_t(j)] = kNone;
      if (i == K && j != G) continue;
      const double d = double(j) / G - double(i) / K;
      for (int k = 0; k <= j; ++k)
        if (prev[std::size_t(k)] < kNone && cached(i, k, j) <= bound &&
            prev[std::size_t(k)] + d * d < cur[std::size_t(j)]) {
          cur[std::size_t(j)] = prev[std::size_t(k)] + d * d;
          from[std::size_t(i)][std::size_t(j)] = k;
        }
    }
    std::swap(prev, cur);
  }
  std::vector<double> th(std::size_t(K) + 1, 0.0);
  for (int i = K, j = G; i >= 1; j = from[std::size_t(i)][std::size_t(j)], --i) {
    if (j < 0) return {};  // no path (steps not finite)
    th[std::size_t(i)] = double(j) / G;
  }
  th[std::size_t(K)] = 1;
  return th;
}

// The steps of a seam measured on the samples.
Candidate measured(const SampledSeam& s, int T, LoopSeam seam, double m) {
  Candidate c;
  const int K = s.K();
  c.l1.assign(std::size_t(K) + 1, 0.0);
  c.rms.assign(std::size_t(K) + 1, 0.0);
  c.departure = 0;
  Combo prev = combo_at(s, T, seam.place(0));
  for (int i = 1; i <= K; ++i) {
    const Combo cur = combo_at(s, T, seam.place(i));
    const Measured x = measure(s, prev, cur);
    c.l1[std::size_t(i)] = x.l1, c.rms[std::size_t(i)] = x.rms;
    c.departure = std::max(c.departure, std::fabs(x.l1 - m) - kOrdinary * m);
    prev = cur;
  }
  c.seam = std::move(seam);
  return c;
}

}  // namespace

LoopSeam loop_seam(const PatchSource& src, int K) {
  LoopSeam uniform;
  uniform.theta.resize(std::size_t(K) + 1);
  for (int i = 0; i <= K; ++i) uniform.theta[std::size_t(i)] = double(i) / K;
  if (K < 2) return uniform;
  const int T = src.frames();
  const SampledSeam s(src, K);
  const OwnSteps own = own_steps(s, ordinary_step(src, K, s.stride()));
  const std::vector<double> kappa0(std::size_t(K) + 1, own.kappa);
  // Every speed of the grid, its profile at the coarse levels, measured; of those within
  // kSpeedTie m of the least largest departure, the fastest (at full speed the uniform
  // profile is a candidate too).
  std::vector<Candidate> all;
  all.push_back(measured(s, T, uniform, own.m));
  for (int n = 0; n <= kSpeeds; ++n) {
    LoopSeam seam;
    seam.speed = 1.0 - double(n) / kSpeeds;
    seam.theta = profile(s, T, seam.speed, kCoarseLevels, own.m, kappa0);
    if (!seam.theta.empty()) all.push_back(measured(s, T, std::move(seam), own.m));
  }
  double least = 1e300;
  for (const Candidate& c : all) least = std::min(least, c.departure);
  Candidate best;
  for (Candidate& c : all)  // in order of falling speed
    if (c.departure <= least + kSpeedTie * own.m) {
      best = std::move(c);
      break;
    }
  // At the chosen speed, the fine profile with each step weighed by its measured mean |dh| /
  // RMS (so that what is evened out is the mean |dh| the seam is measured in), twice.
  for (int round = 0; round < 2; ++round) {
    std::vector<double> kappa = kappa0;
    for (int i = 1; i <= K; ++i)
      if (best.rms[std::size_t(i)] > 0)
        kappa[std::size_t(i)] = best.l1[std::size_t(i)] / best.rms[std::size_t(i)];
    LoopSeam seam;
    seam.speed = best.seam.speed;
    seam.theta = profile(s, T, seam.speed, kLevels, own.m, kappa);
    if (seam.theta.empty()) break;
    Candidate c = measured(s, T, seam, own.m);
    if (c.departure < best.departure) best = std::move(c);
  }
  return best.seam;
}

}  // namespace wc
