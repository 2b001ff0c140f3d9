// Locating grid positions on the written mesh (see surface_locator.h).
#include "author/surface_locator.h"

#include <algorithm>
#include <cmath>

namespace wc {

namespace {

// Barycentric weights of (s, t) in the (s, t) triangle a, b, c; false when it is degenerate.
bool barycentric(const Vec2f& a, const Vec2f& b, const Vec2f& c, double s, double t, double& w0,
                 double& w1, double& w2) {
  const double d = double(b.x - a.x) * (c.y - a.y) - double(c.x - a.x) * (b.y - a.y);
  if (std::fabs(d) < 1e-18) return false;
  w1 = ((s - a.x) * (c.y - a.y) - (c.x - a.x) * (t - a.y)) / d;
  w2 = ((b.x - a.x) * (t - a.y) - (s - a.x) * (b.y - a.y)) / d;
  w0 = 1 - w1 - w2;
  return true;
}

}  // namespace

SurfaceLocator::SurfaceLocator(const Mesh& mesh, int width, int height, bool wrap_x)
    : nx_(std::max(1, wrap_x ? width : width - 1)),
      ny_(std::max(1, height - 1)),
      width_(width),
      height_(height),
      wrap_(wrap_x),
      triangles_(mesh.triangles.size()) {
  // Cells in grid units: cell (i, j) covers s in [i/nx, (i+1)/nx), 1 - t in [j/ny, (j+1)/ny).
  auto cells_of = [&](const std::array<int, 3>& tri, int& i0, int& i1, int& j0, int& j1) {
    float s0 = 2, s1 = -1, u0 = 2, u1 = -1;
    for (int k : tri) {
      const Vec2f st = mesh.st[std::size_t(k)];
      s0 = std::min(s0, st.x), s1 = std::max(s1, st.x);
      u0 = std::min(u0, 1 - st.y), u1 = std::max(u1, 1 - st.y);
    }
    i0 = std::clamp(int(std::floor(s0 * nx_ - 1e-4)), 0, nx_ - 1);
    i1 = std::clamp(int(std::floor(s1 * nx_ + 1e-4)), 0, nx_ - 1);
    j0 = std::clamp(int(std::floor(u0 * ny_ - 1e-4)), 0, ny_ - 1);
    j1 = std::clamp(int(std::floor(u1 * ny_ + 1e-4)), 0, ny_ - 1);
  };
  std::vector<int> count(std::size_t(nx_) * ny_ + 1, 0);
  int i0, i1, j0, j1;
  for (const auto& tri : mesh.triangles) {
    cells_of(tri, i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) ++count[std::size_t(j) * nx_ + i + 1];
  }
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  start_ = count;
  items_.resize(std::size_t(count.back()));
  for (std::size_t n = 0; n < mesh.triangles.size(); ++n) {
    cells_of(mesh.triangles[n], i0, i1, j0, j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        items_[std::size_t(count[std::size_t(j) * nx_ + i]++)] = int(n);
  }
}

MeshPoint SurfaceLocator::locate(const Mesh& mesh, double x, double y) const {
  double s, t;
  if (wrap_) {
    x -= width_ * std::floor(x / width_);
    s = x / width_;
  } else {
    s = width_ > 1 ? std::clamp(x, 0.0, width_ - 1.0) / (width_ - 1) : 0.0;
  }
  t = height_ > 1 ? 1 - std::clamp(y, 0.0, height_ - 1.0) / (height_ - 1) : 0.0;
  const int i = std::clamp(int(s * nx_), 0, nx_ - 1),
            j = std::clamp(int((1 - t) * ny_), 0, ny_ - 1);
  MeshPoint best;
  double best_min = -1e30;
  const std::size_t cell = std::size_t(j) * nx_ + i;
  for (int k = start_[cell]; k < start_[cell + 1]; ++k) {
    const auto& tri = mesh.triangles[std::size_t(items_[std::size_t(k)])];
    double w0, w1, w2;
    if (!barycentric(mesh.st[std::size_t(tri[0])], mesh.st[std::size_t(tri[1])],
                     mesh.st[std::size_t(tri[2])], s, t, w0, w1, w2))
      continue;
    const double m = std::min({w0, w1, w2});
    if (m > best_min) best_min = m, best = {items_[std::size_t(k)], w0, w1, w2};
    if (m >= 0) break;  // inside
  }
  if (best.triangle >= 0 && best_min < 0) {
    // Just outside every triangle (rounding on an edge): clamp onto the nearest one.
    best.w0 = std::max(0.0, best.w0), best.w1 = std::max(0.0, best.w1),
    best.w2 = std::max(0.0, best.w2);
    const double sum = best.w0 + best.w1 + best.w2;
    if (sum > 0) best.w0 /= sum, best.w1 /= sum, best.w2 /= sum;
  }
  return best;
}

Vec3d interpolate(const std::vector<Vec3f>& attr, const Mesh& mesh, const MeshPoint& p) {
  const auto& tri = mesh.triangles[std::size_t(p.triangle)];
  return Vec3d(attr[std::size_t(tri[0])]) * p.w0 + Vec3d(attr[std::size_t(tri[1])]) * p.w1 +
         Vec3d(attr[std::size_t(tri[2])]) * p.w2;
}

}  // namespace wc
