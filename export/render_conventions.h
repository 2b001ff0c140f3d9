// Values of watercast's renderer that the Blender and POV-Ray exports carry (docs/rendering.md
// "Water, ground and absorption"), computed as render/ computes them.
#pragma once
#include <vector>

#include "author/scene.h"
#include "author/shape.h"
#include "core/mesh.h"

namespace wc {

// Surface k's base at rest (its grid, before subdivision) and its points placed in the world
// (the surface's position, rotation and scale), as render/render_run.cpp places them.
struct PlacedBase {
  BaseGrid grid;
  std::vector<Vec3d> world;  // per grid point
};
PlacedBase placed_base(const Scene& scene, std::size_t k);

// The bed's height: environment.ground_depth below the lowest point of every surface's water
// at rest (its placed base), as render/render_run.cpp places it.
double ground_height(const Scene& scene);

// A, the lights' unoccluded downwelling irradiance / pi above the first surface's centre (the
// water's in-scatter is (1 - exp(-a d)) water_color A): the renderer's own estimate
// (render/render.h scene_water_ambient: every light and the sky or HDRI). export/ does not
// link the renderer (docs/architecture.md): the program that links both (apps/main.cpp, and
// export_tests through export/render_ambient_test.cpp) hands it in once with
// set_water_ambient_source; without it water_ambient throws.
using WaterAmbientSource = Vec3d (*)(const Scene& scene);
void set_water_ambient_source(WaterAmbientSource source);
Vec3d water_ambient(const Scene& scene);

}  // namespace wc
