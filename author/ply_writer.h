// The authored surface as a PLY file (../shared/docs/interfaces.md "Authored output"): binary
// little endian, a triangle mesh whose vertices have exactly the float properties
// `x y z nx ny nz s t vx vy vz foam` and whose faces are `property list uchar int
// vertex_indices`. Blender's PLY importer reads it (s,t as the UV map).
#pragma once
#include <filesystem>

#include "core/mesh.h"

namespace wc {

// Written atomically (temporary name, renamed when complete).
void write_surface_ply(const std::filesystem::path& path, const Mesh& mesh);

// Reads a file written by write_surface_ply (the exact header above, triangles only). Throws
// Error naming the file on anything else. For render and export.
Mesh read_surface_ply(const std::filesystem::path& path);

}  // namespace wc
