// Image pyramids for coarse-to-fine optical flow (IPOL 2013 multi-scale Horn–Schunck):
// Gaussian pre-smoothing with σ = 0.6·sqrt(1/η² − 1) before resampling by the zoom factor η,
// and flow prolongation to the next finer scale (vectors scaled by the size ratio).
#pragma once
#include <utility>
#include <vector>

#include "core/field.h"
#include "core/flo_io.h"

namespace wc {

// Separable Gaussian blur (kernel radius ceil(3σ), normalised; borders replicate the nearest
// pixel). σ <= 0 returns a copy.
Field gaussian_blur(const Field& f, float sigma);

// The pre-smoothing σ for a zoom factor η in (0, 1): 0.6·sqrt(1/η² − 1) (≈1.04 for η = 0.5).
float pyramid_sigma(float zoom);

// Resamples to w × h with bilinear interpolation at aligned pixel centres: output pixel i
// samples the input at (i + 0.5)·W/w − 0.5 (a 2×2 average when halving).
Field resize_bilinear(const Field& f, int w, int h);

// Gaussian pre-smoothing with pyramid_sigma(zoom), then resize_bilinear to the given size.
Field downsample(const Field& f, float zoom, int w, int h);

// Sizes of the pyramid levels, finest first: level k+1 = max(1, round(level k · zoom)).
// scales >= 1 asks for that many levels (fewer when a side would drop below 1 pixel);
// scales = 0 adds levels while the smaller side stays >= min_side.
std::vector<std::pair<int, int>> pyramid_sizes(int w, int h, float zoom, int scales,
                                               int min_side = 16);

// Flow of a coarse level brought to the finer size w × h: bilinear at aligned centres, u
// multiplied by w / coarse width and v by h / coarse height (×2 when halving).
FlowField upsample_flow(const FlowField& coarse, int w, int h);

}  // namespace wc
