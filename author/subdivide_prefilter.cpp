// Cubic B-spline prefilter along one line of the cage (see subdivide_prefilter.h).
#include "author/subdivide_prefilter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wc {

namespace {

// The open line: c[0] = x[0], c[n-1] = x[n-1], c[k-1] + 4 c[k] + c[k+1] = 6 x[k] between.
void solve_open(std::vector<double>& x) {
  const int n = int(x.size());
  if (n < 3) return;
  std::vector<double> cp(std::size_t(n), 0.0), dp(std::size_t(n), 0.0);
  for (int k = 1; k <= n - 2; ++k) {
    double d = 6 * x[std::size_t(k)];
    if (k == 1) d -= x[0];
    if (k == n - 2) d -= x[std::size_t(n - 1)];
    const double m = 4.0 - (k > 1 ? cp[std::size_t(k - 1)] : 0.0);
    cp[std::size_t(k)] = 1.0 / m;
    dp[std::size_t(k)] = (d - (k > 1 ? dp[std::size_t(k - 1)] : 0.0)) / m;
  }
  x[std::size_t(n - 2)] = dp[std::size_t(n - 2)];
  for (int k = n - 3; k >= 1; --k)
    x[std::size_t(k)] = dp[std::size_t(k)] - cp[std::size_t(k)] * x[std::size_t(k + 1)];
}

// The closed line: the exact periodic recursive filter, causal then anti-causal pass.
void solve_periodic(std::vector<double>& x) {
  const int n = int(x.size());
  if (n < 3) return;
  const double z = std::sqrt(3.0) - 2.0;
  const double zn = std::pow(z, n);
  double s = 0, zj = 1;
  for (int j = 0; j < n && std::abs(zj) > 1e-300; ++j, zj *= z)
    s += zj * x[std::size_t((n - j) % n)];
  std::vector<double> cp(static_cast<std::size_t>(n));
  cp[0] = s / (1 - zn);
  for (int k = 1; k < n; ++k) cp[std::size_t(k)] = x[std::size_t(k)] + z * cp[std::size_t(k - 1)];
  s = 0, zj = 1;
  for (int j = 0; j < n && std::abs(zj) > 1e-300; ++j, zj *= z)
    s += zj * cp[std::size_t((n - 1 + j) % n)];
  x[std::size_t(n - 1)] = -z * s / (1 - zn);
  for (int k = n - 2; k >= 0; --k)
    x[std::size_t(k)] = z * (x[std::size_t(k + 1)] - cp[std::size_t(k)]);
  for (double& v : x) v *= 6.0;
}

}  // namespace

void bspline_prefilter_line(float* line, std::size_t stride, int n, int components, bool periodic) {
  std::vector<double> x(std::size_t(std::max(n, 0)));
  for (int c = 0; c < components; ++c) {
    for (int k = 0; k < n; ++k) x[std::size_t(k)] = line[std::size_t(k) * stride + c];
    if (periodic)
      solve_periodic(x);
    else
      solve_open(x);
    for (int k = 0; k < n; ++k) line[std::size_t(k) * stride + c] = float(x[std::size_t(k)]);
  }
}

void bspline_limit_line(float* line, std::size_t stride, int n, int components, bool periodic) {
  if (n < 3) return;
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int c = 0; c < components; ++c) {
    for (int k = 0; k < n; ++k) x[std::size_t(k)] = line[std::size_t(k) * stride + c];
    for (int k = 0; k < n; ++k) {
      const bool end = !periodic && (k == 0 || k == n - 1);
      const double v = end ? x[std::size_t(k)]
                           : (x[std::size_t((k + n - 1) % n)] + 4 * x[std::size_t(k)] +
                              x[std::size_t((k + 1) % n)]) /
                                 6;
      line[std::size_t(k) * stride + c] = float(v);
    }
  }
}

}  // namespace wc
