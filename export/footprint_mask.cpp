// A surface's footprint rasterised (footprint_mask.h).
#include "export/footprint_mask.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "export/render_conventions.h"

namespace wc {

namespace {

struct P2 {
  double x, y;
};

double edge(const P2& a, const P2& b, double x, double y) {
  return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
}

// Sets every pixel whose centre lies in triangle abc (either winding).
void fill_triangle(FootprintMask& m, const P2& a, const P2& b, const P2& c) {
  const double dx = (m.x1 - m.x0) / m.width, dy = (m.y1 - m.y0) / m.height;
  const double area = edge(a, b, c.x, c.y);
  if (area == 0) return;
  const double lo_x = std::min({a.x, b.x, c.x}), hi_x = std::max({a.x, b.x, c.x});
  const double lo_y = std::min({a.y, b.y, c.y}), hi_y = std::max({a.y, b.y, c.y});
  const int i0 = std::max(0, int(std::floor((lo_x - m.x0) / dx - 0.5)));
  const int i1 = std::min(m.width - 1, int(std::ceil((hi_x - m.x0) / dx - 0.5)));
  const int j0 = std::max(0, int(std::floor((m.y1 - hi_y) / dy - 0.5)));
  const int j1 = std::min(m.height - 1, int(std::ceil((m.y1 - lo_y) / dy - 0.5)));
  for (int j = j0; j <= j1; ++j) {
    const double y = m.y1 - (j + 0.5) * dy;
    for (int i = i0; i <= i1; ++i) {
      const double x = m.x0 + (i + 0.5) * dx;
      const double w0 = edge(b, c, x, y) / area, w1 = edge(c, a, x, y) / area,
                   w2 = edge(a, b, x, y) / area;
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) m.pixels[std::size_t(j) * m.width + i] = 255;
    }
  }
}

void dilate(FootprintMask& m) {
  const std::vector<unsigned char> in = m.pixels;
  for (int j = 0; j < m.height; ++j)
    for (int i = 0; i < m.width; ++i) {
      bool any = false;
      for (int dj = -1; dj <= 1 && !any; ++dj)
        for (int di = -1; di <= 1 && !any; ++di) {
          const int u = i + di, v = j + dj;
          any = u >= 0 && v >= 0 && u < m.width && v < m.height &&
                in[std::size_t(v) * m.width + u] != 0;
        }
      if (any) m.pixels[std::size_t(j) * m.width + i] = 255;
    }
}

}  // namespace

namespace {

// The image's size and world bounds for surface k's placed base (no pixels set), with the
// base's world x-y points in `p` when it is not null.
FootprintMask footprint_frame(const PlacedBase& placed, int max_side, std::vector<P2>* p) {
  FootprintMask m;
  m.x0 = m.y0 = INFINITY, m.x1 = m.y1 = -INFINITY;
  if (p) p->resize(placed.world.size());
  for (std::size_t i = 0; i < placed.world.size(); ++i) {
    const Vec3d& w = placed.world[i];
    if (p) (*p)[i] = {w.x, w.y};
    m.x0 = std::min(m.x0, w.x), m.x1 = std::max(m.x1, w.x);
    m.y0 = std::min(m.y0, w.y), m.y1 = std::max(m.y1, w.y);
  }
  const double side = std::max({m.x1 - m.x0, m.y1 - m.y0, 1e-9});
  const double px = side / (max_side - 4);
  m.width = std::max(5, int(std::ceil((m.x1 - m.x0) / px)) + 4);
  m.height = std::max(5, int(std::ceil((m.y1 - m.y0) / px)) + 4);
  const double cx = 0.5 * (m.x0 + m.x1), cy = 0.5 * (m.y0 + m.y1);
  m.x0 = cx - 0.5 * m.width * px, m.x1 = cx + 0.5 * m.width * px;
  m.y0 = cy - 0.5 * m.height * px, m.y1 = cy + 0.5 * m.height * px;
  return m;
}

}  // namespace

FootprintMask footprint_bounds(const Scene& scene, std::size_t k, int max_side) {
  return footprint_frame(placed_base(scene, k), max_side, nullptr);
}

FootprintMask footprint_mask(const Scene& scene, std::size_t k, int max_side) {
  const PlacedBase placed = placed_base(scene, k);
  const BaseGrid& b = placed.grid;
  std::vector<P2> p;
  FootprintMask m = footprint_frame(placed, max_side, &p);
  m.pixels.assign(std::size_t(m.width) * m.height, 0);
  const int cols = b.wrap_x ? b.width : b.width - 1;
  for (int y = 0; y + 1 < b.height; ++y)
    for (int x = 0; x < cols; ++x) {
      const int x2 = (x + 1) % b.width;
      const P2 &a = p[b.index(x, y)], &c = p[b.index(x2, y)], &d = p[b.index(x2, y + 1)],
               &e = p[b.index(x, y + 1)];
      fill_triangle(m, a, c, d);
      fill_triangle(m, a, d, e);
    }
  dilate(m);
  return m;
}

}  // namespace wc
