// Horn–Schunck optical flow: coarse-to-fine with warping by default; scales = 1 gives the
// plain single-scale method of Horn & Schunck (1981) that the thesis compares against.
#pragma once
#include "core/field.h"
#include "core/flo_io.h"

namespace wc {

struct HornSchunckParams {
  float alpha = 7.0f;     // smoothness (images in 0..255 units, as IPOL)
  int scales = 0;         // 0 = as many as the image allows (down to ~16 px); 1 = single-scale
  float zoom = 0.5f;      // scale factor between levels
  int warps = 10;         // warpings per scale
  float epsilon = 1e-4f;  // inner-iteration stopping threshold
  int max_iterations = 150;
};

// Flow from frame1 to frame2 (brightness in [0,1]) in pixels.
FlowField horn_schunck(const Field& frame1, const Field& frame2, const HornSchunckParams& p);

}  // namespace wc
