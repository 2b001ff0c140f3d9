// The shaped grid as a Catmull–Clark subdivision surface (OpenSubdiv): the W×H grid is a quad
// cage (closed around on a disc or ring; a disc's rings near the centre keep about one
// vertex a row of arc, zipped together, disc_cage.h, so its centre is no fan of slivers),
// refined uniformly `level` times with boundary interpolation "edge and corner". Each frame
// the cage's values are prefiltered with the inverse B-spline filter (subdivide_prefilter.h;
// on a disc the exact inverse of its limit operator, cage_limit.h) and the last level's
// vertices are evaluated on the limit surface, so the written surface passes through the
// grid's heights, velocities and foam. Far::PrimvarRefiner refines position, velocity and foam as
// vertex primvars and (s,t) as a bilinear face-varying primvar (so a disc's or ring's seam at s = 0
// / 1 is exact), the refined faces are split into triangles, and vertex normals are the
// area-weighted normals of the refined triangles. The topology is built once per scene; each frame
// only re-evaluates the primvars. Counts for an open W×H cage at level l: vertices (2^l (W-1) +
// 1)(2^l (H-1) + 1), triangles 2·4^l (W-1)(H-1) (a disc: fewer, see docs/authoring.md).
#pragma once
#include <cstddef>
#include <memory>

#include "author/shape.h"
#include "core/mesh.h"

namespace wc {

class SurfaceSubdivider {
 public:
  // level in 0..kMaxLevel. The grid's width, height, wrap and centre flags and orientation
  // come from the base.
  SurfaceSubdivider(const BaseGrid& base, int level);
  ~SurfaceSubdivider();
  SurfaceSubdivider(const SurfaceSubdivider&) = delete;
  SurfaceSubdivider& operator=(const SurfaceSubdivider&) = delete;

  static constexpr int kMaxLevel = 4;

  int level() const;
  std::size_t cage_vertex_count() const;
  std::size_t vertex_count() const;  // of the output mesh (refined vertices + seam copies)
  std::size_t triangle_count() const;

  // Sizes `out` and fills what never changes: (s,t) and the triangles.
  void prepare(Mesh& out) const;
  // Per frame: position, velocity, foam and normals of a prepared mesh.
  void evaluate(const ShapedGrid& grid, Mesh& out);

 private:
  // Replaces the cage's values (components floats a vertex) by the control values whose
  // limit surface passes through them (subdivide_prefilter.h).
  void prefilter_cage(float* values, int components);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wc
