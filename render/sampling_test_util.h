// Test helpers for render/'s statistical tests (r2's; render_test_util.h is the test scenes):
// a histogram of sampled directions over the sphere, compared with the numerical integral of
// the density the sampler claims.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "render/rgb.h"

namespace wc::test {

// Bins of equal solid angle: nz bands of world z in [-1, 1] times nphi sectors of azimuth.
struct SphereBins {
  int nz = 16, nphi = 32;
  int index(const Vec3f& w) const {
    const int iz = std::clamp(int((w.z + 1.f) * 0.5f * float(nz)), 0, nz - 1);
    float phi = std::atan2(w.y, w.x);
    if (phi < 0.f) phi += 2.f * kPi;
    const int ip = std::clamp(int(phi / (2.f * kPi) * float(nphi)), 0, nphi - 1);
    return iz * nphi + ip;
  }
  int size() const { return nz * nphi; }
  // The integral of pdf over every bin (midpoint rule on sub x sub points in (z, phi); the
  // solid angle element is dz dphi).
  std::vector<double> integrate(const std::function<double(const Vec3f&)>& pdf, int sub) const {
    std::vector<double> out(size(), 0.0);
    const double dz = 2.0 / (nz * sub), dp = 2.0 * std::numbers::pi / (nphi * sub);
    for (int a = 0; a < nz * sub; ++a) {
      const double z = -1.0 + (a + 0.5) * dz, r = std::sqrt(std::max(0.0, 1.0 - z * z));
      for (int b = 0; b < nphi * sub; ++b) {
        const double phi = (b + 0.5) * dp;
        const Vec3f w{float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
        out[(a / sub) * nphi + b / sub] += pdf(w) * dz * dp;
      }
    }
    return out;
  }
};

// Draws n directions from `sample` (returning false for no sample) and checks each bin's
// count against n times the integral of `pdf` over it: |observed - expected| <=
// 5 sqrt(expected) + rel * expected for bins expecting >= 20 samples, and the total mass.
inline void expect_histogram_matches(const std::function<bool(int, Vec3f&)>& sample,
                                     const std::function<double(const Vec3f&)>& pdf, int n,
                                     const std::string& what, double rel = 0.02,
                                     SphereBins bins = {}, int sub = 12) {
  std::vector<double> counts(bins.size(), 0.0);
  int drawn = 0;
  for (int i = 0; i < n; ++i) {
    Vec3f w;
    if (!sample(i, w)) continue;
    ++drawn;
    ++counts[bins.index(w)];
  }
  const std::vector<double> expected = bins.integrate(pdf, sub);
  double total = 0;
  for (double e : expected) total += e;
  // The sampler's success rate is the density's total mass (1 unless it can fail).
  EXPECT_NEAR(double(drawn) / n, total, 0.01 + 5.0 / std::sqrt(double(n))) << what;
  int bad = 0;
  for (int k = 0; k < bins.size(); ++k) {
    const double e = expected[k] * n;
    if (e < 20) continue;
    if (std::abs(counts[k] - e) > 5.0 * std::sqrt(e) + rel * e) {
      if (++bad <= 5)
        ADD_FAILURE() << what << ": bin " << k << " (z band " << k / bins.nphi << ") observed "
                      << counts[k] << ", pdf integrates to " << e;
    }
  }
  EXPECT_EQ(bad, 0) << what;
}

inline Vec3f spherical(float theta, float phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

}  // namespace wc::test
