// The renderer's ground height and in-scatter ambient for the exports (render_conventions.h).
#include "export/render_conventions.h"

#include <algorithm>
#include <cmath>

#include "author/shape.h"
#include "render/direct_light.h"
#include "render/lights.h"

namespace wc {

double ground_height(const Scene& scene) {
  double z = INFINITY;
  for (std::size_t k = 0; k < scene.surface_count(); ++k) {
    const SurfaceSettings& ss = scene.surface_at(k);
    const BaseGrid b = make_base_grid(ss.base, ss.source->width(), ss.source->height(),
                                      scene.file.string() + ": " + ss.field + ".base");
    const Placement& pl = ss.shape.placement;
    const Mat3 R = pl.rotation();
    for (std::size_t i = 0; i < b.point.size(); ++i)
      z = std::min(z, pl.position.z + (R * (b.point[i] * pl.scale)).z);
  }
  if (!std::isfinite(z)) z = scene.surface.shape.placement.position.z;
  return z - scene.environment.ground_depth;
}

Vec3d water_ambient(const Scene& scene) {
  const LightSet lights(scene);
  const Rgb a =
      downwelling_radiance(lights, Vec3f(scene.surface.shape.placement.position) + Vec3f(0, 0, 1));
  return {a.x, a.y, a.z};
}

}  // namespace wc
