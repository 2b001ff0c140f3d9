// The renderer's ground height and in-scatter ambient for the exports (render_conventions.h).
#include "export/render_conventions.h"

#include <algorithm>
#include <cmath>

#include "author/shape.h"
#include "core/error.h"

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

namespace {
WaterAmbientSource g_water_ambient = nullptr;
}  // namespace

void set_water_ambient_source(WaterAmbientSource source) {
  g_water_ambient = source;
}

Vec3d water_ambient(const Scene& scene) {
  if (!g_water_ambient)
    throw Error(
        "internal: the renderer's water ambient was not handed to export "
        "(set_water_ambient_source)");
  return g_water_ambient(scene);
}

}  // namespace wc
