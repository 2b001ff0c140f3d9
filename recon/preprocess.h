// Preprocessing before shape-from-shading (thesis Section 3.1-3.2: the input is cropped to the
// water, converted to greyscale luminance and low-pass filtered "to remove noise" before the
// Tsai-Shah reconstruction, Appendix A): region of interest, [0,1] luminance, Gaussian blur.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/field.h"

namespace wc {

// A region of interest: the rectangle x..x+w-1, y..y+h-1 of the frame.
struct Roi {
  int x = 0, y = 0, w = 0, h = 0;
};

// Smallest crop the reconstruction accepts (the flow's stencils and the multi-layer pyramid
// need a few pixels in each direction).
constexpr int kMinReconSize = 8;

// Parses "X,Y,W,H" (non-negative integers). UsageError naming `flag` on anything else.
Roi parse_roi(const std::string& text, const std::string& flag = "--roi");
// UsageError naming `flag` and the frame size when the ROI does not lie inside a
// frame_w x frame_h frame or is smaller than kMinReconSize in either direction.
void check_roi(const Roi& roi, int frame_w, int frame_h, const std::string& flag = "--roi");
// The ROI's pixels (the ROI must lie inside f).
Field crop(const Field& f, const Roi& roi);

// Clamps every value to [0,1] (luminance after resampling).
void clamp_unit(Field& f);

// Gaussian low-pass: separable kernel exp(-i^2 / (2 sigma^2)), normalised, radius ceil(3 sigma),
// borders copy the nearest pixel. sigma <= 0 returns the field unchanged.
Field gaussian_lowpass(const Field& f, float sigma);

// 8-bit grey of a [0,1] field (round(255 v), clamped), row-major, for the patch's input frames.
std::vector<std::uint8_t> to_grey_bytes(const Field& f);
// The [0,1] luminance of such bytes (value / 255).
Field from_grey_bytes(const std::vector<std::uint8_t>& bytes, int width, int height);

}  // namespace wc
