// Where a grid position lies on the written (subdivided) mesh: the point of the grid, in the
// surface coordinates (s, t) of docs/authoring.md (s = x/(W-1), x/W closed round; t = 1 -
// y/(H-1)), is found among the mesh's triangles in (s, t) space (a bucket grid over (s, t),
// built once per scene from the prepared mesh, whose (s, t) and triangles never change), and
// its barycentric weights give the point, normal and velocity of the written surface there.
// So a floating object sits on exactly the triangles a renderer draws, at any subdivision
// level and whatever the control mesh (prefiltered, a disc's centre patch).
#pragma once
#include <vector>

#include "core/mesh.h"

namespace wc {

struct MeshPoint {
  int triangle = -1;  // -1: not found (then the caller falls back to the grid)
  double w0 = 0, w1 = 0, w2 = 0;
};

class SurfaceLocator {
 public:
  // `mesh`: prepared (st and triangles set); the grid's size and whether columns wrap round.
  SurfaceLocator(const Mesh& mesh, int width, int height, bool wrap_x);
  std::size_t triangle_count() const { return triangles_; }
  // The triangle holding grid position (x, y) and the barycentric weights.
  MeshPoint locate(const Mesh& mesh, double x, double y) const;

 private:
  int nx_ = 1, ny_ = 1, width_ = 0, height_ = 0;
  bool wrap_ = false;
  std::size_t triangles_ = 0;
  std::vector<int> start_, items_;  // triangles per (s, t) cell, compressed rows
};

// Barycentric interpolation of a vertex attribute at a located point.
Vec3d interpolate(const std::vector<Vec3f>& attr, const Mesh& mesh, const MeshPoint& p);

}  // namespace wc
