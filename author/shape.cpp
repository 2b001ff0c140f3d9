// Shaping (thesis Section 4.6): heights displaced along the base surface's normal, velocities
// mapped through the base's tangent frame, and eq. 4.20 — a grid position mapped onto the
// shaped surface by bilinear interpolation of its vertices.
#include "author/shape.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"

namespace wc {

BaseGrid make_base_grid(const BaseSpec& spec, int width, int height, const std::string& what) {
  if (width < 2 || height < 2)
    throw Error(what + ": the patch must be at least 2×2 samples to carry a surface, got " +
                size_text(width, height));
  switch (spec.kind) {
    case BaseKind::Rectangle:
      return make_rectangle_grid(spec, width, height, what);
    case BaseKind::Strip:
      return make_strip_grid(spec, width, height, what);
    case BaseKind::Disc:
    case BaseKind::Ring:
      return make_polar_grid(spec, width, height, what);
  }
  throw Error(what + ": unknown base");
}

int seam_closure_columns(int width) {
  return std::max(1, width / 8);
}

double seam_closure_weight(int x, int width) {
  const int m = seam_closure_columns(width);
  if (x < m) return 0.5 * (1.0 - double(x) / m);
  const int d = width - 1 - x;
  if (d < m) return -0.5 * (1.0 - double(d) / m);
  return 0.0;
}

double seam_excess(const float* r, int width) {
  const int W = width;
  const double ordinary = 0.5 * ((double(r[1]) - r[0]) + (double(r[W - 1]) - r[W - 2]));
  return (double(r[0]) - r[W - 1]) - ordinary;
}

void shape_frame(const BaseGrid& base, const Field& height, const Field& u, const Field& v,
                 const Field& foam, const ShapeSettings& s, ShapedGrid& out) {
  const int W = base.width, H = base.height;
  if (height.width() != W || height.height() != H || !height.same_size(u) || !height.same_size(v) ||
      !height.same_size(foam))
    throw Error("shape: the frame is " + size_text(height.width(), height.height()) +
                ", the base grid " + size_text(W, H));
  out.width = W;
  out.height = H;
  out.wrap_x = base.wrap_x;
  out.orientation = base.orientation;
  const Mat3 R = s.placement.rotation();
  const double sc = s.placement.scale;
  out.up = normalize(R * Vec3d{0, 0, 1});
  const std::size_t n = std::size_t(W) * H;
  out.position.resize(n);
  out.velocity.resize(n);
  out.foam.resize(n);
  const Vec3d pos0 = s.placement.position;
  const double vel_k = s.fps * sc;
  // A surface closed round in θ: the seam closure (shape.h) on height and velocity.
  const bool close = base.wrap_x && W >= 4;
  std::vector<double> seam_w(close ? std::size_t(W) : 0);
  for (int x = 0; close && x < W; ++x) seam_w[std::size_t(x)] = seam_closure_weight(x, W);
  parallel_for(0, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* hr = height.row(y);
      const float* ur = u.row(y);
      const float* vr = v.row(y);
      const float* fr = foam.row(y);
      const double eh = close ? seam_excess(hr, W) : 0.0, eu = close ? seam_excess(ur, W) : 0.0,
                   ev = close ? seam_excess(vr, W) : 0.0;
      for (int x = 0; x < W; ++x) {
        const std::size_t i = base.index(x, y);
        const double w = close ? seam_w[std::size_t(x)] : 0.0;
        const Vec3d local =
            base.point.at(x, y, W) + base.normal.at(x, y, W) * (s.height_scale * (hr[x] - eh * w));
        out.position[i] = Vec3f(pos0 + R * (local * sc));
        const Vec3d vel =
            base.du.at(x, y, W) * (ur[x] - eu * w) + base.dv.at(x, y, W) * (vr[x] - ev * w);
        out.velocity[i] = Vec3f(R * (vel * vel_k));
        out.foam[i] = std::clamp(fr[x], 0.0f, 1.0f);
      }
    }
  });
}

namespace {

// The four grid points around (x, y) and the weights of eqs. 4.13–4.16.
struct Cell {
  int x0, x1, y0, y1;
  double w1, w3;  // ω1 = x - ⌊x⌋, ω3 = y - ⌊y⌋
};

Cell cell_at(const ShapedGrid& g, double x, double y) {
  Cell c;
  if (g.wrap_x) {
    const double period = g.width;
    x = x - period * std::floor(x / period);
    c.x0 = std::min(int(std::floor(x)), g.width - 1);
    c.x1 = (c.x0 + 1) % g.width;
    c.w1 = x - c.x0;
  } else {
    x = std::clamp(x, 0.0, double(g.width - 1));
    c.x0 = std::min(int(std::floor(x)), g.width - 2);
    c.x1 = c.x0 + 1;
    c.w1 = x - c.x0;
  }
  y = std::clamp(y, 0.0, double(g.height - 1));
  c.y0 = std::min(int(std::floor(y)), g.height - 2);
  c.y1 = c.y0 + 1;
  c.w3 = y - c.y0;
  return c;
}

Vec3d at(const ShapedGrid& g, int x, int y) {
  return Vec3d(g.position[std::size_t(y) * g.width + x]);
}

}  // namespace

Vec3d map_to_surface(const ShapedGrid& g, double x, double y) {
  const Cell c = cell_at(g, x, y);
  const double w1 = c.w1, w2 = 1 - c.w1, w3 = c.w3, w4 = 1 - c.w3;
  // Eq. 4.20.
  return (at(g, c.x1, c.y1) * w3 + at(g, c.x1, c.y0) * w4) * w1 +
         (at(g, c.x0, c.y1) * w3 + at(g, c.x0, c.y0) * w4) * w2;
}

Vec3d surface_normal_at(const ShapedGrid& g, double x, double y) {
  const double h = 0.5;
  const double xa = g.wrap_x ? x - h : std::max(0.0, x - h);
  const double xb = g.wrap_x ? x + h : std::min(double(g.width - 1), x + h);
  const double ya = std::max(0.0, y - h), yb = std::min(double(g.height - 1), y + h);
  const Vec3d tx = map_to_surface(g, xb, y) - map_to_surface(g, xa, y);
  const Vec3d ty = map_to_surface(g, x, yb) - map_to_surface(g, x, ya);
  const Vec3d n = cross(ty, tx) * double(g.orientation);
  return normalize(n, g.up);
}

}  // namespace wc
