// Oblique-camera rectification (beyond the thesis: its videos are filmed at an angle and the
// perspective is the main artefact it leaves unsolved, Section 3.7). Four image points of a
// rectangle on the water, clockwise from top-left, are mapped by a plane homography
// (direct linear transform, Hartley & Zisserman Alg. 4.1 with h33 = 1) onto a W x H top-down
// grid, and every frame is resampled bilinearly onto that grid before shape-from-shading.
#pragma once
#include <array>
#include <string>

#include "core/field.h"

namespace wc {

struct Point2 {
  double x = 0, y = 0;
};

// A 3x3 homography, row-major: (x', y', w') = H (x, y, 1), point = (x'/w', y'/w').
using Homography = std::array<double, 9>;

struct Rectification {
  std::array<Point2, 4> quad;  // image points, clockwise from top-left (x right, y down)
  int width = 0, height = 0;   // the top-down grid
};

// Parses "--rectify x1,y1,...,x4,y4" (eight numbers) and "--rectify-size W,H". UsageError
// naming the flag at fault.
std::array<Point2, 4> parse_rectify_points(const std::string& text,
                                           const std::string& flag = "--rectify");
void parse_rectify_size(const std::string& text, int& width, int& height,
                        const std::string& flag = "--rectify-size");

// UsageError naming `flag` when the quad is not convex, not clockwise on screen (y down), has
// (almost) no area, or a point lies outside the frame_w x frame_h frame (pixel centres
// 0..w-1, 0..h-1).
void check_rectify_quad(const std::array<Point2, 4>& quad, int frame_w, int frame_h,
                        const std::string& flag = "--rectify");

// The homography mapping src[i] to dst[i] (DLT on four correspondences, no three collinear).
Homography homography_from_points(const std::array<Point2, 4>& src,
                                  const std::array<Point2, 4>& dst);
Point2 apply_homography(const Homography& h, Point2 p);

// For each pixel of the W x H grid, the image position it samples: corners (0,0), (W-1,0),
// (W-1,H-1), (0,H-1) map to quad[0..3]. Computed once per clip.
struct RectifyMap {
  Field src_x, src_y;
  int width() const { return src_x.width(); }
  int height() const { return src_x.height(); }
};
RectifyMap make_rectify_map(const Rectification& r);

// Resamples one frame onto the grid (bilinear, clamp-to-edge).
Field rectify_frame(const Field& frame, const RectifyMap& map);

}  // namespace wc
