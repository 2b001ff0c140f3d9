// The OpenVDB grids of one frame (docs/export.md "VDB"), with Houdini's and Blender's
// conventions: `surface`, a narrow-band level set (GRID_LEVEL_SET, half-width 3 voxels,
// negative inside) of the closed water body (water_body.h) made by
// openvdb::tools::meshToVolume through a mesh adapter (no copy of the points); `vel`, a
// Vec3SGrid (VEC_CONTRAVARIANT_RELATIVE, world units per second) and `foam` (float, fog
// volume class) on the same active voxels, interpolated at each voxel's closest point of the
// surface (the floor and walls carry their surface vertex's velocity and no foam).
// World axes as the scene's (z up, Blender's); the transform is linear with voxel size v.
#pragma once
#include <openvdb/openvdb.h>

#include "core/mesh.h"

namespace wc {

openvdb::GridPtrVec make_water_grids(const Mesh& surface, Vec3f up, float depth, double voxel);

}  // namespace wc
