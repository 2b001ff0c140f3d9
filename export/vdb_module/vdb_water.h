// The OpenVDB grids of one frame (docs/export.md "VDB"), with Houdini's and Blender's
// conventions: `surface`, a narrow-band level set (GRID_LEVEL_SET, half-width 3 voxels,
// negative inside) of the closed water body (water_body.h) made by
// openvdb::tools::meshToVolume through a mesh adapter (no copy of the points); `vel`, a
// Vec3SGrid (VEC_CONTRAVARIANT_RELATIVE, world units per second) and `foam` (float, fog
// volume class) on the same active voxels, interpolated at each voxel's closest point of the
// surface (the floor and walls carry their surface vertex's velocity and no foam).
// World axes as the scene's (z up, Blender's); the transform is linear with voxel size v.
// Built inside watercast_vdb.so (export/vdb_module.h): the body comes made from the program.
#pragma once
#include <openvdb/openvdb.h>

#include "core/mesh.h"
#include "export/water_body.h"

namespace wc {

// `body` is make_water_body(surface, ...); vel and foam are read from `surface` through
// body.source.
openvdb::GridPtrVec make_water_grids(const WaterBody& body, const Mesh& surface, double voxel);

}  // namespace wc
