// Adaptive sampling's per-pixel error and stopping rule (see adaptive.h).
#include "render/adaptive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wc {

void PixelError::add_value(double y) {
  ++n;
  const double d = y - mean;
  mean += d / n;
  m2 += d * (y - mean);
}

void PixelError::add(const Rgb& s) {
  add_value(double(luminance(s)));
}

double relative_error(const PixelError& e) {
  if (e.n < 2) return std::numeric_limits<double>::infinity();
  const double var_mean = std::max(0.0, e.m2 / (e.n - 1)) / e.n;
  return std::sqrt(var_mean) / std::max(std::abs(e.mean), kAdaptiveFloor);
}

int next_adaptive_check(int taken, int min_spp, int spp) {
  const int first = std::min(min_spp, spp);
  if (taken < first) return first;
  const int k = (taken - first) / kAdaptiveRound + 1;
  return int(std::min<long long>(spp, first + (long long)k * kAdaptiveRound));
}

bool adaptive_converged(const PixelError& e, double threshold, int min_spp) {
  return e.n >= min_spp && relative_error(e) < threshold;
}

}  // namespace wc
