// Object advection, thesis eqs. 4.11–4.19 (see advect.h).
#include "author/advect.h"

#include <algorithm>
#include <cmath>

namespace wc {

GridMotion grid_motion_of(const BaseGrid& base) {
  GridMotion g;
  g.width = base.width;
  g.height = base.height;
  g.polar = base.wrap_x;
  g.radius0_rows = base.radius0_rows;
  return g;
}

GridMotion plane_motion(int width, int height) {
  GridMotion g;
  g.width = width;
  g.height = height;
  return g;
}

namespace {

double wrap(double x, double period) {
  return x - period * std::floor(x / period);
}

// Bilinear with the columns wrapping round (eqs. 4.11–4.17 on a closed grid).
float sample_wrapped(const Field& f, double x, double y) {
  const int W = f.width();
  x = wrap(x, W);
  y = std::clamp(y, 0.0, double(f.height() - 1));
  const int x0 = std::min(int(std::floor(x)), W - 1), x1 = (x0 + 1) % W;
  const int y0 = std::min(int(std::floor(y)), std::max(0, f.height() - 2));
  const int y1 = std::min(y0 + 1, f.height() - 1);
  const double w1 = x - x0, w3 = y - y0;
  return float(w1 * (w3 * f(x1, y1) + (1 - w3) * f(x1, y0)) +
               (1 - w1) * (w3 * f(x0, y1) + (1 - w3) * f(x0, y0)));
}

}  // namespace

Vec2d clamp_to_grid(const GridMotion& g, Vec2d p) {
  if (g.polar) return {wrap(p.x, g.width), std::clamp(p.y, 0.0, double(g.height - 1))};
  return {std::clamp(p.x, 0.0, double(g.width - 1)), std::clamp(p.y, 0.0, double(g.height - 1))};
}

Vec2d velocity_at(const GridMotion& g, const Field& u, const Field& v, Vec2d p, Vec2d flow) {
  if (g.polar) return {sample_wrapped(u, p.x, p.y) + flow.x, sample_wrapped(v, p.x, p.y) + flow.y};
  return {u.sample(float(p.x), float(p.y)) + flow.x, v.sample(float(p.x), float(p.y)) + flow.y};
}

Vec2d advect_step(const GridMotion& g, const Field& u, const Field& v, Vec2d p, Vec2d flow) {
  const Vec2d vel = velocity_at(g, u, v, p, flow);
  if (!g.polar) return clamp_to_grid(g, {p.x + vel.x, p.y + vel.y});  // eqs. 4.18–4.19
  // Polar grid: column x is θ = 2π x / W, row y is r = radius0 + y (rows); u tangential, v radial.
  const double th = 2 * M_PI * p.x / g.width, r = g.radius0_rows + p.y;
  const double c = std::cos(th), s = std::sin(th);
  const double px = r * c + vel.y * c - vel.x * s;
  const double py = r * s + vel.y * s + vel.x * c;
  const double r2 = std::hypot(px, py);
  const double th2 = r2 > 1e-12 ? std::atan2(py, px) : th;
  return clamp_to_grid(g, {th2 * g.width / (2 * M_PI), r2 - g.radius0_rows});
}

}  // namespace wc
