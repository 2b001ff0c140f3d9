// Height normalisation after SFS (thesis eqs. 3.8, 3.9 and the clip-wide rescale of method.md).
#pragma once
#include <vector>

#include "core/field.h"

namespace wc {

struct HeightRange {
  float lo = 0.0f, hi = 1.0f;
};

// Robust range of the raw depths of a whole clip (percentiles, e.g. 0.5 and 99.5).
HeightRange robust_range(const std::vector<Field>& frames, double lo_percent = 0.5,
                         double hi_percent = 99.5);
// Maps [lo, hi] to [0, 1], clamped.
void rescale_to_unit(Field& f, const HeightRange& r);
// Eq. 3.8: subtract the frame's mean.
void remove_frame_mean(Field& f);
// Eq. 3.9: subtract each pixel's mean over all frames.
void remove_temporal_mean(std::vector<Field>& frames);

}  // namespace wc
