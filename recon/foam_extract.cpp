// Foam maps, thesis Section 4.5 (figure 4.10), read as method.md: a pixel whose luminance E
// exceeds the threshold T is foam, and its luminance is rescaled to [0,1] as (E − T)/(1 − T);
// every other pixel is 0. The result is the animated opacity of a white layer. An optional
// mask (drawn over the first frame) keeps foam only where mask > 0.5.
#include "recon/foam_extract.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

namespace {

// One row: (E − T)/(1 − T) capped at 1 (1 when T = 1) where E > T (and inside the mask), else 0;
// written as selects, each case a loop of its own, so the loops vectorise.
template <bool Masked, bool BelowOne>
void foam_row(const float* e, const float* m, float t, float inv, int w, float* o) {
  for (int x = 0; x < w; ++x) {
    float v = 1.0f;
    if constexpr (BelowOne) {
      const float r = (e[x] - t) * inv;
      v = r < 1.0f ? r : 1.0f;  // std::min(1.0f, r)
    }
    bool foam = e[x] > t;
    if constexpr (Masked) foam = foam & (m[x] > 0.5f);
    o[x] = foam ? v : 0.0f;
  }
}

}  // namespace

Field extract_foam(const Field& brightness, const FoamParams& p, const Field& mask) {
  const float t = p.threshold;
  if (!(t >= 0.0f && t <= 1.0f))
    throw UsageError("foam threshold " + std::to_string(t) + ": expected a value in [0,1]");
  const bool masked = !mask.empty();
  if (masked && !mask.same_size(brightness))
    throw Error("foam mask is " + size_text(mask) + ", the frames are " + size_text(brightness));
  // T = 1 leaves no luminance above it in [0,1]; brighter float input counts as full foam.
  const float inv = t < 1.0f ? 1.0f / (1.0f - t) : 0.0f;
  Field out(brightness.width(), brightness.height(), 0.0f);
  const int w = brightness.width();
  parallel_for(0, brightness.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* m = masked ? mask.row(y) : nullptr;
      const float* e = brightness.row(y);
      float* o = out.row(y);
      if (t < 1.0f)
        masked ? foam_row<true, true>(e, m, t, inv, w, o)
               : foam_row<false, true>(e, m, t, inv, w, o);
      else
        masked ? foam_row<true, false>(e, m, t, inv, w, o)
               : foam_row<false, false>(e, m, t, inv, w, o);
    }
  });
  return out;
}

}  // namespace wc
