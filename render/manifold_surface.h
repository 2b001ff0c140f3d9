// The water surface as the specular manifold solver sees it (docs/rendering.md "Caustics",
// manifold): a function of two continuous coordinates g = (gx, gy) giving the surface point,
// its smooth (interpolated vertex) normal and their derivatives in g. On an Embree grid
// (render/water_grid.h) g is the grid position, gx in [0, width - 1], gy in [0, height - 1]:
// the quad (floor gx, floor gy) is split along the same (x+1, y)-(x, y+1) diagonal as Embree
// splits it, position and normal are the vertices' barycentric interpolation over that triangle
// (at the sample's time: the shutter's two vertex steps interpolated linearly, as Embree's
// motion blur does), so a solution lies exactly on the triangles the rays hit. The flat
// continuation of a body beyond its footprint (render/water_edge.h) is a plane with g = (x, y).
// The derivatives are exact per triangle (position and unnormalised normal are affine there).
#pragma once
#include "core/vecmath.h"

namespace wc {

class WaterGeometry;

struct ManifoldPoint {
  Vec3d p, dp[2];   // position and its derivatives along gx, gy
  Vec3d n, dn[2];   // the interpolated vertex normal (not normalised) and its derivatives
  Vec3d ng;         // the triangle's geometric normal, unit, on the side of n
  double foam = 0;  // the interpolated vertex foam (the share the foam layer takes)
};

struct GridCoords {
  double x = 0, y = 0;
};

class ManifoldSurface {
 public:
  virtual ~ManifoldSurface() = default;
  // The point at g; false outside the surface's domain.
  virtual bool eval(double gx, double gy, ManifoldPoint& out) const = 0;
  // The size of one unit of g in world units near g (for seeding).
  virtual double spacing(double gx, double gy) const = 0;
};

// A water surface of the frame that Embree has as a grid, at ray time `time` in [0, 1].
class GridManifold final : public ManifoldSurface {
 public:
  GridManifold(const WaterGeometry& g, float time);
  bool eval(double gx, double gy, ManifoldPoint& out) const override;
  double spacing(double gx, double gy) const override;
  // The grid coordinates of a hit on triangle `id` (SurfaceHit::prim_id: 2 per quad, the
  // second the upper one) at barycentrics (u, v) (SurfaceHit::bary).
  GridCoords coords(unsigned id, float u, float v) const;

 private:
  Vec3d vertex(int x, int y) const;
  const WaterGeometry& geom_;
  int w_ = 0, h_ = 0;
  const float* v0_ = nullptr;
  const float* v1_ = nullptr;  // nullptr: one step
  float t_ = 0.f;
};

// The horizontal plane z = level, g = (x, y) (a body's flat continuation).
class PlaneManifold final : public ManifoldSurface {
 public:
  explicit PlaneManifold(double level) : z_(level) {}
  bool eval(double gx, double gy, ManifoldPoint& out) const override;
  double spacing(double, double) const override { return 1.0; }

 private:
  double z_;
};

}  // namespace wc
