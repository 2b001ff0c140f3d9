// Adaptive sampling (render.adaptive, `watercast render --adaptive`; docs/rendering.md
// "Adaptive sampling"): a pixel takes its samples in rounds and stops once the relative
// standard error of its mean luminance is below the threshold, after a minimum number of
// samples, or at render.spp. The estimate is the variance of the mean (pbrt-v3's and Mitsuba's
// stopping rule, Cycles' role for its two-half-buffer difference): s² / n over the pixel's own
// samples, so a pixel's samples and its stop depend on nothing but its own draws, which keeps
// images independent of the thread count and the tile order.
#pragma once

#include "render/rgb.h"

namespace wc {

// Luminance below which a pixel's error is measured against this value instead of its own
// mean (linear radiance; sRGB code value ~25 of 255): a black pixel with a little noise stops
// instead of taking every sample.
inline constexpr double kAdaptiveFloor = 0.01;
// Samples between two checks after render.adaptive.min_spp (one camera packet).
inline constexpr int kAdaptiveRound = 16;

// The running mean and variance of a pixel's sample luminances (Welford's update).
struct PixelError {
  int n = 0;
  double mean = 0, m2 = 0;
  void add(const Rgb& sample);
  void add_value(double y);
};

// The relative standard error of the pixel's mean: sqrt(s² / n) / max(mean, kAdaptiveFloor),
// s² the unbiased sample variance; infinite with fewer than two samples.
double relative_error(const PixelError& e);

// The sample count after which the pixel next checks its error, given `taken` samples so far:
// min_spp, then every kAdaptiveRound samples; capped at spp.
int next_adaptive_check(int taken, int min_spp, int spp);

// True when the pixel may stop after its e.n samples: at least min_spp of them and the
// relative error below `threshold`.
bool adaptive_converged(const PixelError& e, double threshold, int min_spp);

}  // namespace wc
