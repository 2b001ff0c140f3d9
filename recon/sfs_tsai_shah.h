// Shape-from-shading, Tsai & Shah (1994), thesis Appendix A, read as ../shared/docs/method.md.
#pragma once
#include "core/field.h"

namespace wc {

struct SfsParams {
  int iterations = 2;
  // Light direction (Sx, Sy, Sz): ps = Sx/Sz, qs = Sy/Sz. Sx = Sy = 0 is replaced by 0.01
  // (the frontal-light rule of the original program).
  float sx = 0.0f, sy = 0.0f, sz = 1.0f;
};

// Raw Tsai–Shah depth Z of a brightness image in [0,1], exactly as the iteration leaves it.
Field sfs_tsai_shah(const Field& brightness, const SfsParams& params);

}  // namespace wc
