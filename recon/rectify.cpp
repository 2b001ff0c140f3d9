// Oblique-camera rectification: a plane homography from four point correspondences (DLT with
// h33 = 1, Hartley & Zisserman Algorithm 4.1, coordinates normalised first, Sec. 4.4.4), and
// bilinear resampling of each frame onto the top-down grid. Not in the thesis (its Section 3.7
// names the oblique camera as a limitation).
#include "recon/rectify.h"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.h"
#include "core/number_list.h"
#include "core/parallel.h"

namespace wc {

namespace {

std::string point_text(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%g,%g)", p.x, p.y);
  return buf;
}

// z of (b - a) x (c - b): positive when a -> b -> c turns clockwise on screen (y down).
double turn(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
}

// Similarity taking the points' centroid to 0 and their mean distance to sqrt(2).
Eigen::Matrix3d normaliser(const std::array<Point2, 4>& p) {
  double cx = 0, cy = 0;
  for (const Point2& q : p) cx += q.x / 4, cy += q.y / 4;
  double d = 0;
  for (const Point2& q : p) d += std::hypot(q.x - cx, q.y - cy) / 4;
  const double s = d > 0 ? std::sqrt(2.0) / d : 1.0;
  Eigen::Matrix3d t;
  t << s, 0, -s * cx, 0, s, -s * cy, 0, 0, 1;
  return t;
}

Point2 transform(const Eigen::Matrix3d& m, const Point2& p) {
  const Eigen::Vector3d v = m * Eigen::Vector3d(p.x, p.y, 1.0);
  return {v.x() / v.z(), v.y() / v.z()};
}

}  // namespace

std::array<Point2, 4> parse_rectify_points(const std::string& text, const std::string& flag) {
  std::vector<double> v;
  if (!parse_number_list(text, v) || v.size() != 8)
    throw UsageError(flag + ": '" + text +
                     "' is not x1,y1,x2,y2,x3,y3,x4,y4 (eight numbers, four image points "
                     "clockwise from top-left)");
  return {Point2{v[0], v[1]}, Point2{v[2], v[3]}, Point2{v[4], v[5]}, Point2{v[6], v[7]}};
}

void parse_rectify_size(const std::string& text, int& width, int& height, const std::string& flag) {
  std::vector<double> v;
  const auto whole = [](double d) { return d == std::floor(d) && d >= 8 && d <= 16384; };
  if (!parse_number_list(text, v) || v.size() != 2 || !whole(v[0]) || !whole(v[1]))
    throw UsageError(flag + ": '" + text + "' is not W,H (two integers, 8 to 16384)");
  width = int(v[0]);
  height = int(v[1]);
}

void check_rectify_quad(const std::array<Point2, 4>& q, int frame_w, int frame_h,
                        const std::string& flag) {
  for (int i = 0; i < 4; ++i)
    if (q[i].x < 0 || q[i].y < 0 || q[i].x > frame_w - 1 || q[i].y > frame_h - 1)
      throw UsageError(flag + ": point " + std::to_string(i + 1) + " " + point_text(q[i]) +
                       " lies outside the " + size_text(frame_w, frame_h) + " frame");
  int cw = 0, ccw = 0;
  for (int i = 0; i < 4; ++i) {
    const double t = turn(q[i], q[(i + 1) % 4], q[(i + 2) % 4]);
    if (t > 1e-9) ++cw;
    if (t < -1e-9) ++ccw;
  }
  double area = 0;  // shoelace; positive for clockwise on screen
  for (int i = 0; i < 4; ++i) area += q[i].x * q[(i + 1) % 4].y - q[(i + 1) % 4].x * q[i].y;
  area /= 2;
  if (ccw == 4)
    throw UsageError(flag + ": the points go anticlockwise; give them clockwise from top-left");
  if (cw != 4)
    throw UsageError(flag + ": the quad " + point_text(q[0]) + point_text(q[1]) + point_text(q[2]) +
                     point_text(q[3]) + " is not convex (or has three points in a line)");
  if (area < 4.0) throw UsageError(flag + ": the quad has almost no area");
}

Homography homography_from_points(const std::array<Point2, 4>& src,
                                  const std::array<Point2, 4>& dst) {
  const Eigen::Matrix3d ts = normaliser(src), td = normaliser(dst);
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const Point2 s = transform(ts, src[i]), d = transform(td, dst[i]);
    a.row(2 * i) << s.x, s.y, 1, 0, 0, 0, -s.x * d.x, -s.y * d.x;
    a.row(2 * i + 1) << 0, 0, 0, s.x, s.y, 1, -s.x * d.y, -s.y * d.y;
    b(2 * i) = d.x;
    b(2 * i + 1) = d.y;
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(a);
  if (!lu.isInvertible()) throw Error("homography: degenerate points (three of them in a line)");
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  Eigen::Matrix3d full = td.inverse() * hn * ts;
  full /= full(2, 2);
  Homography out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[std::size_t(r * 3 + c)] = full(r, c);
  return out;
}

Point2 apply_homography(const Homography& h, Point2 p) {
  const double x = h[0] * p.x + h[1] * p.y + h[2];
  const double y = h[3] * p.x + h[4] * p.y + h[5];
  const double w = h[6] * p.x + h[7] * p.y + h[8];
  return {x / w, y / w};
}

RectifyMap make_rectify_map(const Rectification& r) {
  const double w1 = r.width - 1, h1 = r.height - 1;
  const std::array<Point2, 4> grid = {Point2{0, 0}, Point2{w1, 0}, Point2{w1, h1}, Point2{0, h1}};
  const Homography grid_to_image = homography_from_points(grid, r.quad);
  RectifyMap m{Field(r.width, r.height), Field(r.width, r.height)};
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      const Point2 p = apply_homography(grid_to_image, Point2{double(x), double(y)});
      m.src_x(x, y) = float(p.x);
      m.src_y(x, y) = float(p.y);
    }
  return m;
}

Field rectify_frame(const Field& frame, const RectifyMap& map) {
  Field out(map.width(), map.height());
  parallel_for(0, map.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* sx = map.src_x.row(y);
      const float* sy = map.src_y.row(y);
      float* dst = out.row(y);
      for (int x = 0; x < map.width(); ++x) dst[x] = frame.sample(sx[x], sy[x]);
    }
  });
  return out;
}

}  // namespace wc
