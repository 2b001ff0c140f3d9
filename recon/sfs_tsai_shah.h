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
// Throws UsageError for iterations < 1, a non-finite light or Sz = 0.
Field sfs_tsai_shah(const Field& brightness, const SfsParams& params);

// The same into `z`, reusing `z` and the workspace's buffers when they already have the
// image's size: a video's frames then cost no allocation (fresh pages are expensive).
struct SfsWorkspace {
  Field z_next, s;
};
void sfs_tsai_shah(const Field& brightness, const SfsParams& params, Field& z, SfsWorkspace& ws);

// The light as the update uses it: ps, qs (after the frontal-light rule) and
// 1/sqrt(1 + ps² + qs²).
struct SfsLight {
  float ps = 0.0f, qs = 0.0f, inv_norm = 1.0f;
};
SfsLight sfs_light(const SfsParams& params);

// One Jacobi sweep: reads z_prev (iterate n−1), writes z_next (iterate n), updates the
// per-pixel variance s in place. All fields the brightness's size; z_prev and z_next distinct.
void sfs_iterate(const Field& brightness, const SfsLight& light, const Field& z_prev, Field& z_next,
                 Field& s);

}  // namespace wc
