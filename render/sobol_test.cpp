// The Owen-scrambled Sobol sampler (render.sampler "sobol"): the first 2^m samples of a pixel
// form a (0,m,2)-net in every draw (each elementary interval of area 2^-m holds exactly one
// point), 1-D draws are stratified, scrambles differ per pixel and per draw, and over pixels
// the points are uniform.
#include "render/sobol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "render/sampler.h"

namespace wc {
namespace {

// Draw `draw` (after `draw` earlier 2-D draws) of samples 0..n-1 of pixel (px, py).
std::vector<Vec2f> pixel_points(std::uint64_t seed, int px, int py, int draw, int n) {
  std::vector<Vec2f> v;
  for (int i = 0; i < n; ++i) {
    Sampler s(seed, px, py, i, SampleSequence::Sobol);
    for (int d = 0; d < draw; ++d) (void)s.get2d();
    v.push_back(s.get2d());
  }
  return v;
}

TEST(Sobol, EveryElementaryIntervalHoldsOnePointAtPowersOfTwo) {
  for (auto [px, py] : {std::pair{0, 0}, std::pair{17, 5}, std::pair{300, 211}})
    for (int draw : {0, 1, 4, 13})
      for (int m = 0; m <= 10; ++m) {
        const int n = 1 << m;
        const auto pts = pixel_points(3, px, py, draw, n);
        for (int k = 0; k <= m; ++k) {  // intervals 2^-k wide, 2^-(m-k) high
          std::vector<int> cells(std::size_t(n), 0);
          for (const Vec2f& p : pts) {
            const int cx = int(p.x * float(1 << k)), cy = int(p.y * float(1 << (m - k)));
            ++cells[std::size_t(cx * (1 << (m - k)) + cy)];
          }
          for (int c : cells)
            ASSERT_EQ(c, 1) << "pixel " << px << "," << py << " draw " << draw << " n " << n
                            << " intervals 2^-" << k << " x 2^-" << (m - k);
        }
      }
}

TEST(Sobol, TheRawPairIsANetTo65536Points) {
  // 32-bit fractions, m = 16, every shape of elementary interval.
  const int m = 16, n = 1 << m;
  std::vector<std::array<std::uint32_t, 2>> pts;
  for (int i = 0; i < n; ++i)
    pts.push_back(sobol_owen_2d(reverse_index(std::uint32_t(i)), 0x9e3779b97f4a7c15ULL));
  for (int k = 0; k <= m; k += 4) {
    std::vector<int> cells(std::size_t(n), 0);
    for (const auto& p : pts) {
      const std::uint32_t cx = k ? p[0] >> (32 - k) : 0u;
      const std::uint32_t cy = m - k ? p[1] >> (32 - (m - k)) : 0u;
      ++cells[(std::size_t(cx) << (m - k)) + cy];
    }
    for (int c : cells) ASSERT_EQ(c, 1) << "k " << k;
  }
}

TEST(Sobol, OneDimensionalDrawsAreStratified) {
  for (int m : {3, 6, 9}) {
    const int n = 1 << m;
    std::vector<int> cells(std::size_t(n), 0);
    for (int i = 0; i < n; ++i) {
      Sampler s(8, 40, 2, i, SampleSequence::Sobol);
      (void)s.get2d();
      ++cells[std::size_t(s.get1d() * float(n))];
    }
    for (int c : cells) ASSERT_EQ(c, 1) << "n " << n;
  }
}

// The coordinates of pixel_points, flat (Vec2f has no ==).
std::vector<float> flat(std::uint64_t seed, int px, int py, int draw, int n) {
  std::vector<float> v;
  for (const Vec2f& p : pixel_points(seed, px, py, draw, n)) v.insert(v.end(), {p.x, p.y});
  return v;
}

TEST(Sobol, ScramblesDifferPerPixelPerDrawAndPerSeed) {
  const auto a = flat(1, 10, 10, 0, 16);
  EXPECT_NE(a, flat(1, 11, 10, 0, 16));
  EXPECT_NE(a, flat(1, 10, 11, 0, 16));
  EXPECT_NE(a, flat(2, 10, 10, 0, 16));
  EXPECT_NE(a, flat(1, 10, 10, 1, 16));
  EXPECT_EQ(a, flat(1, 10, 10, 0, 16));  // a pure function of its inputs
  // Sample 0 of 4096 pixels: 4096 different points (no shared scramble).
  std::set<std::pair<float, float>> first;
  for (int k = 0; k < 4096; ++k) {
    const Vec2f p = pixel_points(1, k % 64, k / 64, 0, 1)[0];
    first.insert({p.x, p.y});
  }
  EXPECT_EQ(first.size(), 4096u);
}

TEST(Sobol, UniformOverPixels) {
  // Sample 5 of 64000 pixels in draw 2: chi-square over an 8x8 grid (63 dof, p ~ 0.0002).
  std::vector<int> bins(64, 0);
  const int n = 64000;
  for (int k = 0; k < n; ++k) {
    Sampler s(4, k % 400, k / 400, 5, SampleSequence::Sobol);
    (void)s.get2d(), (void)s.get2d();
    const Vec2f u = s.get2d();
    ASSERT_GE(u.x, 0.f);
    ASSERT_LT(u.x, 1.f);
    ASSERT_GE(u.y, 0.f);
    ASSERT_LT(u.y, 1.f);
    ++bins[std::size_t(int(u.x * 8) * 8 + int(u.y * 8))];
  }
  double chi2 = 0;
  for (int c : bins) chi2 += (c - 1000.0) * (c - 1000.0) / 1000.0;
  EXPECT_LT(chi2, 110.0);
}

TEST(Sobol, DrawsOfOnePixelAreUncorrelated) {
  // The x of draw 0 against the x of draw 1 over 1024 samples: each draw is shuffled by its own
  // key, so the pairing is a random permutation, not the diagonal of an unpadded sequence.
  const int n = 1024;
  const auto d0 = pixel_points(6, 3, 4, 0, n), d1 = pixel_points(6, 3, 4, 1, n);
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const double x = d0[std::size_t(i)].x, y = d1[std::size_t(i)].x;
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  const double cov = sxy / n - sx / n * sy / n;
  const double r = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_LT(std::abs(r), 0.1);  // 3.2 sigma of a random pairing's r (1 / sqrt(n))
}

}  // namespace
}  // namespace wc
