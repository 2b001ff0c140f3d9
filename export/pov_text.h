// POV-Ray text for the exporter (docs/export.md "POV-Ray"): world points and vectors in
// POV-Ray's left-handed, y-up axes (ours are right-handed, z up: <x, y, z> is written
// <x, z, y>, which swaps the handedness too), and mesh2 objects written with std::to_chars
// (shortest round-trip floats), formatted in parallel blocks.
#pragma once
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace wc {

// "<x, z, y>" of a world vector, shortest round-trip digits.
std::string pov_vec(const Vec3d& v);
std::string pov_num(double v);

// Writes `#declare NAME = mesh2 { vertex_vectors normal_vectors [uv_vectors] face_indices }`
// of the mesh (positions, normals and (s,t) when present) to f, `extra` (e.g. " inside_vector
// y\n") before its closing brace. Returns false on a write error.
bool write_pov_mesh2(std::FILE* f, const char* name, const std::vector<Vec3f>& position,
                     const std::vector<Vec3f>& normal, const std::vector<Vec2f>& st,
                     const std::vector<std::array<int, 3>>& triangles, const char* extra = "");

}  // namespace wc
