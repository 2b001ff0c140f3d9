// The renderer's ground height and in-scatter ambient for the exports (render_conventions.h).
#include "export/render_conventions.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace wc {

PlacedBase placed_base(const Scene& scene, std::size_t k) {
  const SurfaceSettings& ss = scene.surface_at(k);
  PlacedBase b{make_base_grid(ss.base, ss.source->width(), ss.source->height(),
                              scene.file.string() + ": " + ss.field + ".base"),
               {}};
  const Placement& pl = ss.shape.placement;
  const Mat3 R = pl.rotation();
  b.world.resize(b.grid.point.size());
  for (std::size_t i = 0; i < b.world.size(); ++i)
    b.world[i] = pl.position + R * (b.grid.point[i] * pl.scale);
  return b;
}

double ground_height(const Scene& scene) {
  double z = INFINITY;
  for (std::size_t k = 0; k < scene.surface_count(); ++k)
    for (const Vec3d& p : placed_base(scene, k).world) z = std::min(z, p.z);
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
