// The rectangle base (thesis Section 4.6: "a rectangular mesh with the same resolution as the
// height field"): size_x × size_y world units centred on the origin in the z = 0 plane; grid
// column i at x = (i/(W-1) - 1/2) size_x, row j at y = (1/2 - j/(H-1)) size_y, normal +z.
#include <cmath>
#include <utility>
#include <vector>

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
  const double dx = spec.size_x / (width - 1), dy = spec.size_y / (height - 1);
  // Separable (base_field.h): point (i dx - size_x/2, size_y/2 - j dy, 0) as the column's
  // x plus the row's y, exactly the values a per-point array held.
  const std::size_t W = std::size_t(width), H = std::size_t(height);
  const Vec3d zero{0, 0, 0};
  std::vector<Vec3d> px(W), py(H);
  for (int i = 0; i < width; ++i) px[std::size_t(i)] = {i * dx - 0.5 * spec.size_x, 0.0, 0.0};
  for (int j = 0; j < height; ++j) py[std::size_t(j)] = {0.0, 0.5 * spec.size_y - j * dy, 0.0};
  g.point = BaseField(std::move(px), std::move(py));
  g.normal = BaseField(std::vector<Vec3d>(W, zero), std::vector<Vec3d>(H, Vec3d{0, 0, 1}));
  g.du = BaseField(std::vector<Vec3d>(W, Vec3d{dx, 0, 0}), std::vector<Vec3d>(H, zero));
  g.dv = BaseField(std::vector<Vec3d>(W, Vec3d{0, -dy, 0}), std::vector<Vec3d>(H, zero));
  return g;
}

}  // namespace wc
