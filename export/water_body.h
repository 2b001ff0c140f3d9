// The closed water body of one frame (for the OpenVDB level set, docs/export.md "VDB"): the
// authored surface, its seam copies welded (a disc's or ring's s = 0 / 1 column), a floor that
// is the surface moved down by `depth` along the placed base's up vector (faces reversed),
// and side walls along the surface's boundary edges. Triangles 0..top_triangles-1 are the
// surface's; vertex k of the floor (k >= top_vertices) lies below vertex k - top_vertices.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "core/mesh.h"

namespace wc {

struct WaterBody {
  std::vector<Vec3f> position;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> source;  // per body vertex: the surface mesh vertex it comes from
  std::size_t top_vertices = 0, top_triangles = 0;
};

WaterBody make_water_body(const Mesh& surface, Vec3f up, float depth);

// Surface area of the base at rest and length of its boundary (world units), for the voxel
// estimate: a narrow band of half-width 3 voxels round the closed body holds about
// 6 (2 area + perimeter depth) / voxel² voxels.
double estimated_band_voxels(double area, double perimeter, double depth, double voxel);

}  // namespace wc
