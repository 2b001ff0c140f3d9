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
  parallel_for(0, brightness.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* e = brightness.row(y);
      const float* m = masked ? mask.row(y) : nullptr;
      float* o = out.row(y);
      for (int x = 0; x < brightness.width(); ++x) {
        if (!(e[x] > t) || (m && !(m[x] > 0.5f))) continue;
        o[x] = t < 1.0f ? std::min(1.0f, (e[x] - t) * inv) : 1.0f;
      }
    }
  });
  return out;
}

}  // namespace wc
