// The rectangle base (thesis Section 4.6: "a rectangular mesh with the same resolution as the
// height field"): size_x × size_y world units centred on the origin in the z = 0 plane; grid
// column i at x = (i/(W-1) - 1/2) size_x, row j at y = (1/2 - j/(H-1)) size_y, normal +z.
#include <cmath>

#include "author/shape.h"
#include "core/error.h"

namespace wc {

BaseGrid make_rectangle_grid(const BaseSpec& spec, int width, int height, const std::string& what) {
  if (!(spec.size_x > 0) || !(spec.size_y > 0) || !std::isfinite(spec.size_x) ||
      !std::isfinite(spec.size_y))
    throw Error(what + ".size: expected two positive numbers");
  BaseGrid g;
  g.kind = BaseKind::Rectangle;
  g.width = width;
  g.height = height;
  g.orientation = 1;
  const std::size_t n = std::size_t(width) * height;
  g.point.resize(n);
  g.normal.assign(n, Vec3d{0, 0, 1});
  const double dx = spec.size_x / (width - 1), dy = spec.size_y / (height - 1);
  g.du.assign(n, Vec3d{dx, 0, 0});
  g.dv.assign(n, Vec3d{0, -dy, 0});
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      g.point[g.index(i, j)] = {i * dx - 0.5 * spec.size_x, 0.5 * spec.size_y - j * dy, 0.0};
  return g;
}

}  // namespace wc
