// Colour coding of optical flow by the Middlebury benchmark's colour wheel (Baker et al.,
// "A Database and Evaluation Methodology for Optical Flow", 2011): the hue is the flow's
// direction on a 55-colour wheel (red→yellow→green→cyan→blue→magenta, in steps RY=15,
// YG=6, GC=4, CB=11, BM=13, MR=6), the saturation its length relative to a maximum radius;
// zero flow is white, flow longer than the maximum is the hue darkened to 75 %.
#pragma once
#include <array>
#include <cstdint>

#include "core/field.h"
#include "core/image_io.h"

namespace wc {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

constexpr int kFlowWheelColours = 55;
// The wheel, colour 0 = red (255,0,0); entries are integers as in the benchmark's code.
const std::array<std::array<int, 3>, kFlowWheelColours>& flow_color_wheel();

// Colour of a flow vector already divided by the maximum radius (length 1 = full
// saturation). Flow (1,0) is red, (0,1) orange-yellow, (−1,0) cyan-blue, (0,−1) violet;
// a non-finite component gives black.
Rgb8 flow_color(float fx, float fy);

// True for the benchmark's "unknown" vectors (|u| or |v| > 1e9, or not finite).
bool flow_unknown(float u, float v);

// Largest |(u,v)| over the known vectors (0 for an all-zero or all-unknown field).
float max_flow_radius(const Field& u, const Field& v);

// The whole field coded; max_radius > 0 normalises by it, otherwise by the field's own
// maximum radius. Unknown vectors are black.
RgbImage flow_to_color(const Field& u, const Field& v, float max_radius = 0.0f);

}  // namespace wc
