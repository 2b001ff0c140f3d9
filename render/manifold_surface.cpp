// The water surface for the manifold solver (see manifold_surface.h).
#include "render/manifold_surface.h"

#include <algorithm>
#include <cmath>

#include "render/water_geometry.h"

namespace wc {

GridManifold::GridManifold(const WaterGeometry& g, float time)
    : geom_(g),
      w_(g.grid()->width),
      h_(g.grid()->height),
      v0_(g.vertex_step(0)),
      v1_(g.steps() > 1 ? g.vertex_step(1) : nullptr),
      t_(time) {}

Vec3d GridManifold::vertex(int x, int y) const {
  const std::size_t j = 3 * (std::size_t(y) * std::size_t(w_) + std::size_t(x));
  // Embree's linear motion blur: (1 - t) step 0 + t step 1, in float as Embree does.
  if (!v1_) return {double(v0_[j]), double(v0_[j + 1]), double(v0_[j + 2])};
  const float a = 1.f - t_, b = t_;
  return {double(a * v0_[j] + b * v1_[j]), double(a * v0_[j + 1] + b * v1_[j + 1]),
          double(a * v0_[j + 2] + b * v1_[j + 2])};
}

bool GridManifold::eval(double gx, double gy, ManifoldPoint& o) const {
  if (!(gx >= 0.0 && gy >= 0.0 && gx <= double(w_ - 1) && gy <= double(h_ - 1))) return false;
  const int cx = std::min(int(gx), w_ - 2), cy = std::min(int(gy), h_ - 2);
  const double fx = gx - cx, fy = gy - cy;
  const ShadeVertex* sh = geom_.shade();
  auto normal = [&](int x, int y) {
    const Vec3f& n = sh[std::size_t(y) * std::size_t(w_) + std::size_t(x)].n;
    return Vec3d(n);
  };
  // The triangle Embree hits at (fx, fy) (render/water_grid.cpp grid_triangle): a + u (b - a)
  // + v (c - a), with (u, v) = (fx, fy) below the diagonal, (1 - fx, 1 - fy) above it.
  const bool lower = fx + fy <= 1.0;
  const int ax = lower ? cx : cx + 1, ay = lower ? cy : cy + 1;
  const int bx = lower ? cx + 1 : cx, cyy = lower ? cy + 1 : cy;
  const Vec3d a = vertex(ax, ay), b = vertex(bx, ay), c = vertex(ax, cyy);
  const Vec3d na = normal(ax, ay), nb = normal(bx, ay), nc = normal(ax, cyy);
  const double u = lower ? fx : 1.0 - fx, v = lower ? fy : 1.0 - fy;
  const double s = lower ? 1.0 : -1.0;  // d(u, v) / d(gx, gy)
  o.p = a + (b - a) * u + (c - a) * v;
  o.dp[0] = (b - a) * s;
  o.dp[1] = (c - a) * s;
  o.n = na + (nb - na) * u + (nc - na) * v;
  o.dn[0] = (nb - na) * s;
  o.dn[1] = (nc - na) * s;
  o.ng = normalize(cross(o.dp[0], o.dp[1]), Vec3d{0, 0, 1});
  if (dot(o.ng, o.n) < 0.0) o.ng = -o.ng;
  auto foam = [&](int x, int y) {
    return double(sh[std::size_t(y) * std::size_t(w_) + std::size_t(x)].foam);
  };
  const double fa = foam(ax, ay);
  o.foam = fa + (foam(bx, ay) - fa) * u + (foam(ax, cyy) - fa) * v;
  return true;
}

double GridManifold::spacing(double gx, double gy) const {
  ManifoldPoint m;
  if (!eval(std::clamp(gx, 0.0, double(w_ - 1)), std::clamp(gy, 0.0, double(h_ - 1)), m))
    return 1.0;
  return std::sqrt(std::max(1e-30, length(cross(m.dp[0], m.dp[1]))));
}

GridCoords GridManifold::coords(unsigned id, float u, float v) const {
  const unsigned quad = id / 2;
  const int x = int(quad % unsigned(w_ - 1)), y = int(quad / unsigned(w_ - 1));
  if (id % 2 == 0) return {x + double(u), y + double(v)};
  return {x + 1.0 - double(u), y + 1.0 - double(v)};
}

bool PlaneManifold::eval(double gx, double gy, ManifoldPoint& o) const {
  o.p = {gx, gy, z_};
  o.dp[0] = {1, 0, 0};
  o.dp[1] = {0, 1, 0};
  o.n = o.ng = {0, 0, 1};
  o.dn[0] = o.dn[1] = {0, 0, 0};
  return true;
}

}  // namespace wc
