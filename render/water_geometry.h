// One water surface of the frame in Embree (docs/rendering.md "Geometry"): an Embree grid where
// its triangles form one (render/water_grid.h), else its triangle mesh; the topology made once,
// the vertices of each frame written for every time step of the shutter (motion blur from the
// authored per-vertex velocities) and the BVH refit or rebuilt; a hit on it interpolated from
// the mesh (smooth shading normal, (s, t), velocity, foam). World (render/geometry.h) holds one
// per surface beside its opaque geometry; the shadow filters (render/shadow_filter.h) read its
// WaterSurface.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "core/field.h"
#include "core/mesh.h"
#include "render/device.h"
#include "render/hit.h"
#include "render/water_grid.h"

namespace wc {

// One water surface of one frame.
struct SurfaceFrame {
  const Mesh* mesh = nullptr;       // must live until the frame is rendered
  const Field* foam_map = nullptr;  // in (s, t) (rows from t = 1); nullptr: per-vertex foam
  bool closed_around = false;       // disc/ring map: s = i / w, wrapping
};

// How much of a hit its caller reads (World::intersect, intersect_shading, intersect_shape).
enum class HitDetail {
  Shape,    // kind, distance, position and the water's normals: a shadow ray crossing the water
  Shading,  // and (s, t), foam, height: a path's later vertices
  Full,     // and the water's velocity (camera hits: the motion AOV, the velocity style)
};

class WaterGeometry {
 public:
  // The geometry of m's topology (every frame's mesh must have it): a grid where `try_grid`
  // and the triangles form one; `steps` time steps (2: motion blur); the BVH refit each frame
  // when `refit`, else rebuilt. Its shadow filters are set (render/shadow_filter.h).
  WaterGeometry(const EmbreeDevice& device, const Mesh& m, bool try_grid, int steps, bool refit);
  WaterGeometry(const WaterGeometry&) = delete;
  WaterGeometry& operator=(const WaterGeometry&) = delete;

  RTCGeometry get() const { return geom_.get(); }
  bool is_grid() const { return grid_ != nullptr; }
  std::size_t triangles() const { return triangles_; }

  // The frame's vertices at the shutter's ends, `dt` seconds apart (0 with one step), then
  // commits the geometry. Throws when the mesh's topology is not the first frame's.
  void update(const SurfaceFrame& frame, float dt);

  // What specular manifold sampling reads (render/manifold_surface.h): the grid (nullptr:
  // triangles), the time steps' vertices in Embree's order (3 floats each, step s at
  // vertex_step(s)), the vertex normals in the same order, and the frame's bounds on the
  // normals' slope (max |n_xy| / n_z) and on the vertices' heights (both steps).
  const WaterGrid* grid() const { return grid_.get(); }
  int steps() const { return steps_; }
  const float* vertex_step(int s) const {
    return vertices_.data() + std::size_t(s) * (3 * nv_ + 1);
  }
  const ShadeVertex* shade() const { return shade_.data(); }
  float max_slope() const { return max_slope_; }
  float max_z() const { return max_z_; }
  float min_z() const { return min_z_; }

  // Hit `h` (position and distance set) on primitive `prim` at Embree's (u, v) with Embree's
  // geometric normal `ng_raw`: the water's normals, and per `detail` its (s, t), foam, height
  // above `rest_z` and velocity.
  void fill_hit(unsigned prim, float u, float v, const Vec3f& ng_raw, float rest_z,
                HitDetail detail, SurfaceHit& h) const;

 private:
  const EmbreeDevice& device_;
  std::unique_ptr<WaterGrid> grid_;  // Embree has a grid (render/water_grid.h), else triangles
  EmbreeGeometry geom_;
  SurfaceFrame frame_;
  WaterSurface surface_;  // the filters' user data: frame_.mesh and grid_
  std::size_t nv_ = 0;
  int steps_ = 1;
  // Every time step's vertices, each padded (Embree's 16-byte loads read one float past the
  // last vertex); in the grid's order on a grid.
  std::vector<float> vertices_;
  std::vector<ShadeVertex> shade_;  // the mesh's normals, (s, t), foam in the same order
  // Triangles: the index buffer is the mesh's own triangles, shared with Embree (no copy):
  // where it lies. How many the mesh has.
  const void* indices_ = nullptr;
  std::size_t triangles_ = 0;
  float max_slope_ = 0.f, max_z_ = 0.f, min_z_ = 0.f;  // this frame's (update)
};

}  // namespace wc
