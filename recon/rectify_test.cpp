// Rectification: a synthetic top-down checkerboard seen through a known homography is
// rectified back; bad quads are rejected with the flag named.
#include "recon/rectify.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "tests/support/errors.h"

namespace wc {
namespace {

using test_support::error_of;

// A checkerboard with soft edges (squares of 16 grid units), defined everywhere, so the
// oblique view can be rendered exactly (no resampling of its own).
float board(double u, double v) {
  const double s = std::sin(M_PI * (u + 0.5) / 16.0) * std::sin(M_PI * (v + 0.5) / 16.0);
  return float(0.5 + 0.5 * std::tanh(4.0 * s));
}

TEST(Rectify, HomographyMapsTheFourPointsAndInvertsItself) {
  const std::array<Point2, 4> a = {Point2{0, 0}, Point2{159, 0}, Point2{159, 119}, Point2{0, 119}};
  const std::array<Point2, 4> b = {Point2{70.5, 40}, Point2{250, 52}, Point2{330, 270},
                                   Point2{10, 250}};
  const Homography h = homography_from_points(a, b);
  const Homography back = homography_from_points(b, a);
  for (int i = 0; i < 4; ++i) {
    const Point2 p = apply_homography(h, a[std::size_t(i)]);
    EXPECT_NEAR(p.x, b[std::size_t(i)].x, 1e-9);
    EXPECT_NEAR(p.y, b[std::size_t(i)].y, 1e-9);
  }
  for (const Point2 q : {Point2{13, 77}, Point2{100.25, 3.5}}) {
    const Point2 r = apply_homography(back, apply_homography(h, q));
    EXPECT_NEAR(r.x, q.x, 1e-9);
    EXPECT_NEAR(r.y, q.y, 1e-9);
  }
}

TEST(Rectify, ObliqueCheckerboardIsRectifiedBack) {
  const int gw = 160, gh = 120;  // the top-down grid
  const int iw = 352, ih = 288;  // the camera image
  // A perspective view: the far edge (top) foreshortened, as a camera looking down a river.
  const std::array<Point2, 4> quad = {Point2{110, 60}, Point2{250, 64}, Point2{330, 260},
                                      Point2{20, 250}};
  const std::array<Point2, 4> grid = {Point2{0, 0}, Point2{gw - 1.0, 0}, Point2{gw - 1.0, gh - 1.0},
                                      Point2{0, gh - 1.0}};
  const Homography image_to_grid = homography_from_points(quad, grid);
  Field image(iw, ih, 0.5f);
  for (int y = 0; y < ih; ++y)
    for (int x = 0; x < iw; ++x) {
      const Point2 g = apply_homography(image_to_grid, Point2{double(x), double(y)});
      image(x, y) = board(g.x, g.y);
    }
  check_rectify_quad(quad, iw, ih);
  const RectifyMap map = make_rectify_map(Rectification{quad, gw, gh});
  ASSERT_EQ(map.width(), gw);
  ASSERT_EQ(map.height(), gh);
  const Field top = rectify_frame(image, map);
  double err = 0, worst = 0, naive = 0;
  for (int y = 0; y < gh; ++y)
    for (int x = 0; x < gw; ++x) {
      const double e = std::abs(top(x, y) - board(x, y));
      err += e;
      worst = std::max(worst, e);
      naive += std::abs(image(x, y) - board(x, y));  // the unrectified view, for scale
    }
  err /= gw * gh;
  naive /= gw * gh;
  EXPECT_LT(err, 0.02);  // only the bilinear interpolation of the oblique view is left
  EXPECT_LT(worst, 0.25);
  EXPECT_GT(naive, 0.2);  // while the oblique view itself is nothing like the board
  // The corners of the grid sample the quad's points exactly.
  EXPECT_NEAR(map.src_x(0, 0), 110.0f, 1e-3);
  EXPECT_NEAR(map.src_y(gw - 1, gh - 1), 260.0f, 1e-3);
}

TEST(Rectify, RejectsNonConvexAnticlockwiseDegenerateAndOutsideQuads) {
  const auto rejects = [](const std::array<Point2, 4>& q, const char* says) {
    const std::string e = error_of<UsageError>([&] { check_rectify_quad(q, 352, 288); });
    EXPECT_NE(e.find("--rectify"), std::string::npos) << e;
    EXPECT_NE(e.find(says), std::string::npos) << e;
  };
  // A dart (the third point pushed inside).
  rejects({Point2{10, 10}, Point2{300, 10}, Point2{120, 80}, Point2{10, 250}}, "not convex");
  // A bow-tie (points 3 and 4 swapped).
  rejects({Point2{10, 10}, Point2{300, 10}, Point2{10, 250}, Point2{300, 250}}, "not convex");
  // Anticlockwise on screen.
  rejects({Point2{10, 10}, Point2{10, 250}, Point2{300, 250}, Point2{300, 10}}, "anticlockwise");
  // Three points in a line.
  rejects({Point2{10, 10}, Point2{100, 10}, Point2{200, 10}, Point2{10, 250}}, "not convex");
  // Outside the frame.
  rejects({Point2{10, 10}, Point2{352, 10}, Point2{300, 250}, Point2{10, 250}}, "outside");
  rejects({Point2{10, -1}, Point2{300, 10}, Point2{300, 250}, Point2{10, 250}}, "outside");
  // A clockwise convex quad is fine.
  check_rectify_quad({Point2{0, 0}, Point2{351, 0}, Point2{351, 287}, Point2{0, 287}}, 352, 288);
}

TEST(Rectify, ParsesPointsAndSize) {
  const auto q = parse_rectify_points("1,2,3.5,4,5,6,7,8.25");
  EXPECT_EQ(q[1].x, 3.5);
  EXPECT_EQ(q[3].y, 8.25);
  int w = 0, h = 0;
  parse_rectify_size("200,120", w, h);
  EXPECT_EQ(w, 200);
  EXPECT_EQ(h, 120);
  for (const char* bad :
       {"", "1,2,3,4,5,6,7", "1,2,3,4,5,6,7,8,9", "a,2,3,4,5,6,7,8", "1,2,3,4,5,6,7,nan"}) {
    const std::string e = error_of<UsageError>([&] { parse_rectify_points(bad); });
    EXPECT_NE(e.find("--rectify"), std::string::npos) << bad;
  }
  for (const char* bad : {"", "200", "200,120,3", "4,100", "200.5,100", "x,y"}) {
    const std::string e = error_of<UsageError>([&] { parse_rectify_size(bad, w, h); });
    EXPECT_NE(e.find("--rectify-size"), std::string::npos) << bad;
  }
}

}  // namespace
}  // namespace wc
